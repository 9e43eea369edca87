"""The energy budgets of a collision's two runs, in units of the initial
kinetic energy K0 of the drops in their centre-of-mass frame:

- VOF (the vof case's function objects liquidKineticEnergy, interfaceArea
  and liquidVolume): kinetic rho/2 int alpha |U|^2 dV, surface
  sigma int |grad alpha| dV above the two spheres' sigma pi (D_l^2 + D_s^2),
  and dissipated, K0 + S0 - kinetic - surface (viscous, numerical and the
  gas's share). The mesh's integrals are scaled to the whole drops by the
  liquid volume (a wedge or a half domain).
- SPH (the kineticEnergy and energy function objects): kinetic, its
  kernel-resolved part and the particles' fluctuation, the surface energy of
  a pair-force model above its initial value, and the internal energy."""
import math
import os

import numpy as np

from . import fields


def initial(c):
    """K0 and the surface energy S0 of the two spheres, and their volume"""
    Dl = c.diameter
    Ds = c.diameter*c.sizeRatio
    ml, ms = (c.rho*math.pi/6*D**3 for D in (Dl, Ds))
    K0 = 0.5*ml*ms/(ml + ms)*c.relativeVelocity**2
    S0 = c.sigma*math.pi*(Dl**2 + Ds**2)
    return K0, S0, math.pi/6*(Dl**3 + Ds**3)


def vofEnergy(vof, c):
    """Rows (time, kinetic, surface - S0, dissipated) / K0 at the writes, or
    None for a case without the function objects"""
    pp = os.path.join(vof, "postProcessing")
    paths = [os.path.join(pp, n, "0", "volFieldValue.dat") for n in
             ("liquidKineticEnergy", "interfaceArea", "liquidVolume")]
    if not all(os.path.isfile(p) for p in paths):
        return None
    ke, area, vol = (fields.table(p) for p in paths)
    K0, S0, V0 = initial(c)
    scale = V0/vol[0, 1]
    rows = []
    for (t, u2), (_, a) in zip(ke, area):
        K = 0.5*c.rho*u2*scale
        S = c.sigma*a*scale
        rows.append((t, K/K0, (S - S0)/K0, (K0 + S0 - K - S)/K0))
    return rows


def sphEnergy(sph):
    """Rows (time, kinetic, resolved, fluctuation, surface - its initial,
    internal) / K0 at the kineticEnergy object's times, or None"""
    pp = os.path.join(sph, "postProcessing")
    kPath = os.path.join(pp, "kineticEnergy", "0", "kineticEnergy.dat")
    ePath = os.path.join(pp, "energy", "0", "energy.dat")
    if not (os.path.isfile(kPath) and os.path.isfile(ePath)):
        return None
    k, e = fields.table(kPath), fields.table(ePath)
    K0, s0 = k[0, 1], e[0, 4]
    # The energy object's surface and internal energy at the kineticEnergy
    # object's times (the two write at their own step intervals)
    surface, internal = (np.interp(k[:, 0], e[:, 0], e[:, col])
                         for col in (4, 2))
    return [(t, total/K0, resolved/K0, fluct/K0, (s - s0)/K0, u/K0)
            for (t, total, resolved, fluct), s, u
            in zip(k[:, :4], surface, internal)]
