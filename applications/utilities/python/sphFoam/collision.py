"""A collision case written by collisionCase: <case>/collisionParameters
(the numbers collisionCase derived, with Ashgriz & Poo's expected regime),
<case>/sph and <case>/vof, and the drop counts and extents of both methods
with the same definitions:
  - a major drop holds at least 10% of the smaller initial drop's volume,
    a satellite less (at least 2 cells or particles);
  - extents of the liquid in major drops: along the collision axis x, and
    twice the largest distance from the parallel axis through their
    centroid (on the wedge: the wedge axis), each plus one cell or spacing.
The SPH numbers are the solver's own (the collisionOutcome function
object); the VOF ones are measured here on interFoam's ascii fields."""
import math
import os

import numpy as np

from . import fields, foamDict

SATELLITE_FRACTION = 0.1

_NAMES = ["rho", "mu", "sigma", "densityRatio", "viscosityRatio",
          "writeInterval", "weberNumber", "relativeVelocity",
          "impactParameter", "sizeRatio", "diameter", "diameterSmall",
          "ohnesorgeNumber", "reynoldsNumber", "weberReflexive",
          "weberStretching", "vofCellsPerRadius", "vofWedgeAngle",
          "vofCellSize", "vofVolumeScale", "sphSpacing",
          "sphParticlesPerDrop", "sphSoundSpeed"]


class Collision:
    """The entries of <case>/collisionParameters as attributes (weberNumber,
    impactParameter, ..., expectedRegime, headOn)"""

    def __init__(self, case):
        path = os.path.join(case, "collisionParameters")
        if not os.path.isfile(path):
            raise foamDict.FoamDictError(
                "%s: missing (write the case with collisionCase)" % path)
        for n in _NAMES:
            setattr(self, n, foamDict.scalar(path, n))
        self.expectedRegime = foamDict.word(path, "expectedRegime")
        self.headOn = foamDict.word(path, "headOn") == "true"
        self.vofDomain = foamDict.vector(path, "vofDomain")


def classify_history(nMajor, nSat, B, reflexiveMaxB=0.3):
    """Regime from the history of major-drop counts: merged = one major drop
    at some time; then separation if >= 2 major drops at the end"""
    nMajor = np.asarray(nMajor)
    if len(nMajor) == 0:
        return "none"
    final = nMajor[-1]
    if not np.any(nMajor == 1):
        return "none" if final >= 2 else "coalescence"
    if final >= 2:
        return ("reflexiveSeparation" if B < reflexiveMaxB
                else "stretchingSeparation")
    if nSat[-1] > 0:
        return "coalescence (with %d satellite%s)" % (
            nSat[-1], "s" if nSat[-1] > 1 else "")
    return "coalescence"


def sphHistory(sph):
    """Per write time of an SPH case, the collisionOutcome row at or before
    it: time, nMajor, nSatellites, axial, radial"""
    # Time, nDrops, nSatellites, axialExtent, radialExtent
    d = fields.table(os.path.join(sph, "postProcessing", "collisionOutcome",
                                  "0", "outcome.dat"), (0, 2, 3, 14, 15))
    rows = []
    for t, _ in fields.timeDirs(sph):
        k = np.searchsorted(d[:, 0], t*(1 + 1e-9), side="right") - 1
        if t > 0 and k >= 0:
            rows.append({"time": t, "nMajor": int(d[k, 1]),
                         "nSatellites": int(d[k, 2]), "axial": d[k, 3],
                         "radial": d[k, 4]})
    return rows


def sphOutcome(sph):
    """regime and massInMesh of the collisionOutcome summary, or None"""
    path = os.path.join(sph, "postProcessing", "collisionOutcome", "0",
                        "outcome")
    if not os.path.isfile(path):
        return None
    return {"regime": foamDict.word(path, "regime"),
            "massInMesh": foamDict.scalar(path, "massInMesh")}


def _components(n, a, b):
    """Labels 0..k-1 of the connected components of n nodes, edges (a, b)"""
    labels = np.arange(n)
    while len(a):
        m = np.minimum(labels[a], labels[b])
        new = labels.copy()
        np.minimum.at(new, a, m)
        np.minimum.at(new, b, m)
        while not np.array_equal(new[new], new):
            new = new[new]
        if np.array_equal(new, labels):
            break
        labels = new
    return np.unique(labels, return_inverse=True)[1]


class VofCase:
    """Connected liquid (alpha.water >= 0.5, cells sharing a face) of an
    interFoam case at each write, from its ascii fields and the cell centres
    and volumes that its Allrun writes at time 0"""

    def __init__(self, vof, coll):
        mesh = os.path.join(vof, "constant", "polyMesh")
        neigh = fields.readList(os.path.join(mesh, "neighbour")).astype(int)
        owner = fields.readList(os.path.join(mesh, "owner")).astype(int)
        self.owner, self.neigh = owner[:len(neigh)], neigh
        self.C = fields.readInternalField(os.path.join(vof, "0", "C"))
        self.V = fields.readInternalField(os.path.join(vof, "0", "V"))
        self.vof, self.coll = vof, coll

    def analyse(self, tdir):
        coll = self.coll
        a = fields.readInternalField(os.path.join(self.vof, tdir,
                                                  "alpha.water"))
        w = a*self.V
        idx = np.flatnonzero(a >= 0.5)
        liquid = a >= 0.5
        sel = liquid[self.owner] & liquid[self.neigh]
        remap = -np.ones(len(a), dtype=int)
        remap[idx] = np.arange(len(idx))
        comp = _components(len(idx), remap[self.owner[sel]],
                           remap[self.neigh[sel]])
        nComp = comp.max() + 1 if len(idx) else 0
        vol = np.bincount(comp, w[idx], nComp)*coll.vofVolumeScale
        mult = np.ones(nComp, dtype=int)
        if not coll.headOn:
            # a region off the symmetry plane has a mirror image
            zmin = np.full(nComp, np.inf)
            np.minimum.at(zmin, comp, self.C[idx, 2])
            off = zmin >= coll.vofCellSize
            vol, mult = np.where(off, vol/2, vol), np.where(off, 2, 1)
        major = vol >= SATELLITE_FRACTION*math.pi/6*coll.diameterSmall**3
        sat = ~major & (np.bincount(comp, minlength=nComp) >= 2)
        res = {"liquidVolume": w.sum()*coll.vofVolumeScale,
               "nMajor": int(mult[major].sum()),
               "nSatellites": int(mult[sat].sum()), "axial": 0.0,
               "radial": 0.0}
        keep = major[comp] if major.any() else np.ones(len(idx), bool)
        c = self.C[idx][keep]
        if len(c):
            yc = 0.0
            if not coll.headOn:
                yc = np.sum(w[idx][keep]*c[:, 1])/np.sum(w[idx][keep])
            r = np.hypot(c[:, 1] - yc, c[:, 2])
            res["axial"] = c[:, 0].max() - c[:, 0].min() + coll.vofCellSize
            res["radial"] = 2*r.max() + coll.vofCellSize
        return res

    def history(self):
        rows = []
        for t, d in fields.timeDirs(self.vof):
            if os.path.isfile(os.path.join(self.vof, d, "alpha.water")):
                rows.append(dict(self.analyse(d), time=t))
        return rows
