"""A collision case written by collisionCase: its collisionParameters, the
drop counts and extents of its sph/ and vof/ runs (the collisionOutcome and
liquidRegions function objects'), the regimes compared, Ashgriz & Poo's
boundaries."""
import io
import os
import subprocess

import numpy as np

from . import fields, foamDict


class Collision:
    """The entries of <case>/collisionParameters as attributes (weberNumber,
    impactParameter, ..., expectedRegime, vofDomain; headOn a bool)"""

    def __init__(self, case):
        path = os.path.join(case, "collisionParameters")
        if not os.path.isfile(path):
            raise foamDict.FoamDictError(
                "%s: missing (write the case with collisionCase)" % path)
        for n in foamDict.keywords(path):
            if n != "FoamFile":
                setattr(self, n, foamDict.value(path, n))
        self.headOn = self.headOn == "true"


def category(regime):
    """The class in which regimes are compared: coalescence with or without
    satellites and fragmentation are coalescence"""
    if regime and (regime.startswith("coalescence") or regime == "fragmentation"):
        return "coalescence"
    return regime


def boundaries(sizeRatio=1):
    """B, We_R, We_S arrays of Ashgriz & Poo's boundaries as the C++
    utility ashgrizPooBoundaries prints them (the formulas' one home); inf
    where a boundary does not exist"""
    r = subprocess.run(["ashgrizPooBoundaries", "-sizeRatio", str(sizeRatio)],
                       capture_output=True, text=True, check=True)
    return np.loadtxt(io.StringIO(r.stdout), unpack=True)


def classify_history(rows, B, reflexiveMaxB=0.3):
    """Regime from the major-drop counts of vofHistory's rows: merged = one
    major drop at some time; then separation if >= 2 at the end"""
    nMajor = np.array([r["nMajor"] for r in rows])
    if len(nMajor) == 0:
        return "none"
    final, nSat = nMajor[-1], rows[-1]["nSatellites"]
    if not np.any(nMajor == 1):
        return "none" if final >= 2 else "coalescence"
    if final >= 2:
        return ("reflexiveSeparation" if B < reflexiveMaxB
                else "stretchingSeparation")
    if nSat > 0:
        return "coalescence (with %d satellite%s)" % (
            nSat, "s" if nSat > 1 else "")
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


def vofHistory(vof):
    """The drops of an interFoam case at each write, as its liquidRegions
    function object (src/vofFunctionObjects) counts them: connected liquid
    (alpha.water >= 0.5, cells sharing a face), run here by postProcess
    with the case's system/liquidRegions"""
    dat = os.path.join(vof, "postProcessing", "liquidRegions", "0",
                       "liquidRegions.dat")
    if os.path.exists(dat):
        os.remove(dat)
    r = subprocess.run(["postProcess", "-case", vof, "-dict",
                        os.path.abspath(os.path.join(vof, "system", "liquidRegions")),
                        "-fields", "(alpha.water)"], capture_output=True, text=True)
    if r.returncode != 0 or not os.path.isfile(dat):
        raise RuntimeError("postProcess liquidRegions failed in %s:\n%s"
                           % (vof, r.stdout[-2000:] + r.stderr))
    return [{"time": t, "nMajor": int(n), "nSatellites": int(ns),
             "liquidVolume": v, "axial": a, "radial": rad}
            for t, n, ns, v, a, rad in fields.table(dat)]
