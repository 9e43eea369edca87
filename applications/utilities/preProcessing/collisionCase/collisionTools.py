"""Shared code of collisionCase (case generator) and sphVofCompare (SPH-VOF
comparison): a small OpenFOAM dictionary parser, the collision description
read from a collisionDict, the Ashgriz & Poo (1990) regime boundaries, and the
readers of both methods' results (drop counts and extents).

Only Debian's python3 and numpy are needed.
"""
import math
import os
import re

import numpy as np


# ---------------------------------------------------------------------------
# OpenFOAM dictionary parser (entries, sub-dictionaries, lists; comments)
# ---------------------------------------------------------------------------

class DictError(Exception):
    """A bad or missing entry: the message names the file and the entry."""


_tokenRe = re.compile(r'"[^"]*"|[(){};]|[^\s(){};"]+')


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def parse_foam_dict(path):
    """Parse an OpenFOAM dictionary file into nested python dicts; values are
    token lists (strings, or nested lists for parentheses)."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise DictError("%s: cannot read: %s" % (path, e.strerror))
    tokens = _tokenRe.findall(_strip_comments(text))
    pos = [0]

    def parse_list():
        out = []
        while True:
            if pos[0] >= len(tokens):
                raise DictError("%s: unbalanced '('" % path)
            t = tokens[pos[0]]
            pos[0] += 1
            if t == ")":
                return out
            if t == "(":
                out.append(parse_list())
            else:
                out.append(t)

    def parse_dict(top):
        d = {}
        while pos[0] < len(tokens):
            key = tokens[pos[0]]
            pos[0] += 1
            if key == "}":
                if top:
                    raise DictError("%s: unbalanced '}'" % path)
                return d
            if key in ("{", "(", ")", ";"):
                raise DictError("%s: unexpected '%s'" % (path, key))
            if key.startswith("#") or key.startswith("$"):
                raise DictError("%s: '%s' is not supported here" % (path, key))
            if pos[0] < len(tokens) and tokens[pos[0]] == "{":
                pos[0] += 1
                d[key] = parse_dict(False)
                continue
            value = []
            while True:
                if pos[0] >= len(tokens):
                    raise DictError("%s: entry '%s' has no closing ';'"
                                    % (path, key))
                t = tokens[pos[0]]
                pos[0] += 1
                if t == ";":
                    break
                if t == "(":
                    value.append(parse_list())
                elif t in ("{", "}", ")"):
                    raise DictError("%s: entry '%s': unexpected '%s'"
                                    % (path, key, t))
                else:
                    value.append(t)
            d[key] = value
        if not top:
            raise DictError("%s: unbalanced '{'" % path)
        return d

    return parse_dict(True)


class Entries:
    """Typed look-up of entries with errors naming the file and the entry."""

    def __init__(self, path):
        self.path = path
        self.d = parse_foam_dict(path)
        self.used = set()

    def _get(self, name):
        node = self.d
        for part in name.split("/"):
            if not isinstance(node, dict) or part not in node:
                return None
            node = node[part]
        self.used.add(name)
        return node

    def has(self, name):
        return self._get(name) is not None

    def err(self, name, what):
        return DictError("%s: entry '%s': %s" % (self.path, name, what))

    def scalar(self, name, default=None, lo=None, hi=None, loOpen=False):
        v = self._get(name)
        if v is None:
            if default is None:
                raise self.err(name, "missing")
            return default
        if isinstance(v, dict) or len(v) != 1 or isinstance(v[0], list):
            raise self.err(name, "expected one number, got %s" % _show(v))
        try:
            x = float(v[0])
        except ValueError:
            raise self.err(name, "'%s' is not a number" % v[0])
        if not math.isfinite(x):
            raise self.err(name, "'%s' is not a finite number" % v[0])
        if lo is not None and (x < lo or (loOpen and x == lo)):
            raise self.err(name, "%g is out of range (must be %s %g)"
                           % (x, ">" if loOpen else ">=", lo))
        if hi is not None and x > hi:
            raise self.err(name, "%g is out of range (must be <= %g)"
                           % (x, hi))
        return x

    def integer(self, name, default=None, lo=None, hi=None):
        x = self.scalar(name, default, lo, hi)
        if x != int(x):
            raise self.err(name, "%g is not an integer" % x)
        return int(x)

    def check_unknown(self, allowed):
        """Every entry must be a known one (catches misspellings)."""
        def walk(node, prefix):
            for k, v in node.items():
                if k == "FoamFile" and not prefix:
                    continue
                name = prefix + k
                if isinstance(v, dict):
                    if name not in allowed:
                        raise DictError("%s: unknown sub-dictionary '%s' "
                                        "(known entries: %s)"
                                        % (self.path, name,
                                           ", ".join(sorted(allowed))))
                    walk(v, name + "/")
                elif name not in allowed:
                    raise DictError("%s: unknown entry '%s' (known entries: "
                                    "%s)" % (self.path, name,
                                             ", ".join(sorted(allowed))))
        walk(self.d, "")


def _show(v):
    if isinstance(v, list):
        return " ".join(_show(x) if isinstance(x, list) else x for x in v)
    return str(v)


def foam_value(path, name):
    """One scalar entry (a/b/c) of an OpenFOAM dictionary, as float."""
    e = Entries(path)
    return e.scalar(name)


def foam_vector(path, name):
    e = Entries(path)
    v = e._get(name)
    if v is None or len(v) != 1 or not isinstance(v[0], list) or len(v[0]) != 3:
        raise e.err(name, "expected a vector (x y z)")
    return np.array([float(x) for x in v[0]])


# ---------------------------------------------------------------------------
# Ashgriz & Poo (1990) regime boundaries (doc/validation.md, section 2)
# ---------------------------------------------------------------------------

def weber_reflexive(B, Delta=1.0):
    """We above which reflexive separation occurs; inf where the formula has
    no positive value (large B)."""
    xi = B*(1 + Delta)/2
    if xi >= 1:
        return math.inf
    eta1 = 2*(1 - xi)**2*math.sqrt(1 - xi**2) - 1
    eta2 = 2*(Delta - xi)**2*math.sqrt(max(Delta**2 - xi**2, 0)) - Delta**3
    den = Delta**6*eta1 + eta2
    num = 3*(7*(1 + Delta**3)**(2.0/3) - 4*(1 + Delta**2))*Delta \
        * (1 + Delta**3)**2
    if den <= 0:
        return math.inf
    return num/den


def weber_stretching(B, Delta=1.0):
    """We above which stretching separation occurs (inf for B = 0)."""
    tau = (1 - B)*(1 + Delta)
    phis = 1 - (2 - tau)**2*(1 + tau)/4 if tau > 1 else tau**2*(3 - tau)/4
    phil = (1 - (2*Delta - tau)**2*(Delta + tau)/(4*Delta**3) if tau > Delta
            else tau**2*(3*Delta - tau)/(4*Delta**3))
    den = Delta**2*((1 + Delta**3) - (1 - B**2)*(phis + Delta**3*phil))
    if den <= 0:
        return math.inf
    return 4*(1 + Delta**3)**2*math.sqrt(
        3*(1 + Delta)*(1 - B)*(Delta**3*phis + phil))/den


def ashgriz_poo_regime(We, B, Delta=1.0):
    """Expected regime of a water collision (no bouncing: water at 1 atm)."""
    weR, weS = weber_reflexive(B, Delta), weber_stretching(B, Delta)
    if We > weS and B > 0:
        return "stretchingSeparation"
    if We > weR:
        return "reflexiveSeparation"
    return "coalescence"


# ---------------------------------------------------------------------------
# The collision described by a collisionDict
# ---------------------------------------------------------------------------

ALLOWED = {
    "liquid", "liquid/rho", "liquid/mu", "liquid/sigma",
    "gas", "gas/densityRatio", "gas/viscosityRatio",
    "diameter", "sizeRatio", "weberNumber", "relativeVelocity",
    "impactParameter", "initialGap", "endTime", "writeInterval",
    "vof", "vof/cellsPerRadius", "vof/wedgeAngle", "vof/maxCo",
    "vof/domain",
    "sph", "sph/particlesPerDrop", "sph/soundSpeedFactor", "sph/soundSpeed",
    "sph/alpha", "sph/maxCo",
}


class Collision:
    """The physics of one binary collision, and the derived quantities.

    Frame: the collision axis is x; the larger drop ("left", diameter D) is
    at x < 0 and moves in +x, the smaller ("right", diameter Delta D) at
    x > 0 moves in -x; the centre of mass is at the origin and at rest. An
    impact parameter B offsets the drops in y by X = B (d_s + d_l)/2.
    """

    def __init__(self, path):
        self.path = os.path.abspath(path)
        e = Entries(path)
        e.check_unknown(ALLOWED)
        self.rho = e.scalar("liquid/rho", lo=0, loOpen=True)
        self.mu = e.scalar("liquid/mu", lo=0, loOpen=True)
        self.sigma = e.scalar("liquid/sigma", lo=0, loOpen=True)
        self.densityRatio = e.scalar("gas/densityRatio", lo=0, loOpen=True,
                                     hi=1e-3)
        self.viscosityRatio = e.scalar("gas/viscosityRatio", lo=0,
                                       loOpen=True, hi=1)
        self.D = e.scalar("diameter", lo=0, loOpen=True)
        self.sizeRatio = e.scalar("sizeRatio", 1.0, lo=0, loOpen=True, hi=1)
        self.B = e.scalar("impactParameter", 0.0, lo=0, hi=0.95)
        hasWe, hasV = e.has("weberNumber"), e.has("relativeVelocity")
        if hasWe == hasV:
            raise DictError("%s: give exactly one of the entries "
                            "'weberNumber' and 'relativeVelocity'"
                            % self.path)
        self.Ds = self.sizeRatio*self.D
        if hasWe:
            self.We = e.scalar("weberNumber", lo=0, loOpen=True)
            self.V = math.sqrt(self.We*self.sigma/(self.rho*self.Ds))
        else:
            self.V = e.scalar("relativeVelocity", lo=0, loOpen=True)
            self.We = self.rho*self.V**2*self.Ds/self.sigma
        self.gap = e.scalar("initialGap", 0.1, lo=0, loOpen=True, hi=1)
        self.endTime = e.scalar("endTime", lo=0, loOpen=True)
        self.writeInterval = e.scalar("writeInterval", lo=0, loOpen=True)
        if self.writeInterval > self.endTime:
            raise e.err("writeInterval", "%g is larger than endTime %g"
                        % (self.writeInterval, self.endTime))
        # VOF
        self.cellsPerRadius = e.integer("vof/cellsPerRadius", 15, lo=3,
                                        hi=200)
        self.wedgeAngle = e.scalar("vof/wedgeAngle", 5.0, lo=0, loOpen=True,
                                   hi=10)
        self.vofMaxCo = e.scalar("vof/maxCo", 0.3, lo=0, loOpen=True, hi=1)
        # SPH
        self.particlesPerDrop = e.integer("sph/particlesPerDrop", 1000,
                                          lo=10, hi=10000000)
        if e.has("sph/soundSpeed") and e.has("sph/soundSpeedFactor"):
            raise DictError("%s: give at most one of 'sph/soundSpeed' and "
                            "'sph/soundSpeedFactor'" % self.path)
        if e.has("sph/soundSpeed"):
            self.c0 = e.scalar("sph/soundSpeed", lo=0, loOpen=True)
        else:
            self.c0 = e.scalar("sph/soundSpeedFactor", 10.0, lo=1)*self.V
        self.sphAlpha = e.scalar("sph/alpha", 0.05, lo=0, hi=1)
        self.sphMaxCo = e.scalar("sph/maxCo", 0.3, lo=0, loOpen=True, hi=1)
        self.domain = self._domain(e)

        # Geometry: centres with the centre of mass at the origin
        Rl, Rs = self.D/2, self.Ds/2
        ml, ms = Rl**3, Rs**3
        M = ml + ms
        L = Rl + Rs + self.gap*self.Ds        # centre distance along x
        self.X = self.B*(Rl + Rs)             # offset along y
        self.centreL = np.array([-L*ms/M, self.X*ms/M, 0.0])
        self.centreS = np.array([L*ml/M, -self.X*ml/M, 0.0])
        self.velL = np.array([self.V*ms/M, 0.0, 0.0])
        self.velS = np.array([-self.V*ml/M, 0.0, 0.0])
        self.headOn = self.B == 0
        self.dx = self.Ds/2/self.cellsPerRadius       # VOF cell size
        self.sphSpacing = self.D*(math.pi/6/self.particlesPerDrop)**(1.0/3)

    def _domain(self, e):
        """Half-lengths of the domain, in larger-drop radii: (x, y, z) for
        3D (z from 0 on the symmetry plane), (x, r) for the wedge."""
        name = "vof/domain"
        if e.has(name):
            v = e._get(name)
            if len(v) != 1 or not isinstance(v[0], list) or len(v[0]) != 3:
                raise e.err(name, "expected (x y z) half-lengths in larger "
                            "drop radii")
            try:
                d = [float(x) for x in v[0]]
            except ValueError:
                raise e.err(name, "not numbers")
            if min(d) < 1.5:
                raise e.err(name, "every half-length must be >= 1.5 radii")
            return d
        if self.B == 0:
            return [6.0, 3.5, 3.5]
        return [6.0, 3.0, 2.0]

    # Dimensionless numbers
    @property
    def Oh(self):
        return self.mu/math.sqrt(self.rho*self.sigma*self.Ds)

    @property
    def Re(self):
        return self.rho*self.V*self.Ds/self.mu

    def capillaryTime(self):
        return math.sqrt(self.rho*(self.Ds/2)**3/self.sigma)

    def vofCapillaryDeltaT(self):
        """Brackbill et al. (1992): dt < sqrt(rho_avg dx^3/(2 pi sigma))."""
        rhoAvg = 0.5*self.rho*(1 + self.densityRatio)
        return math.sqrt(rhoAvg*self.dx**3/(2*math.pi*self.sigma))

    def expectedRegime(self):
        return ashgriz_poo_regime(self.We, self.B, self.sizeRatio)


# ---------------------------------------------------------------------------
# Regimes, common to both methods
# ---------------------------------------------------------------------------

SATELLITE_FRACTION = 0.1     # a major drop has >= 10% of the smaller drop


def classify_history(times, nMajor, nSat, B, reflexiveMaxB=0.3):
    """Regime from the history of major-drop counts: merged = one major drop
    at some time; then separation if >= 2 major drops at the end."""
    nMajor = np.asarray(nMajor)
    if len(nMajor) == 0:
        return "none"
    merged = np.any(nMajor == 1)
    final = nMajor[-1]
    if not merged:
        return "none" if final >= 2 else "coalescence"
    if final >= 2:
        after = np.argmax(nMajor == 1)
        if np.any(nMajor[after:] == 1):
            return ("reflexiveSeparation" if B < reflexiveMaxB
                    else "stretchingSeparation")
    if nSat[-1] > 0:
        return "coalescence (with %d satellite%s)" % (
            nSat[-1], "s" if nSat[-1] > 1 else "")
    return "coalescence"


# ---------------------------------------------------------------------------
# Connectivity
# ---------------------------------------------------------------------------

def connected_components(n, a, b):
    """Labels 0..k-1 of the components of a graph of n nodes and the edges
    (a[i], b[i])."""
    labels = np.arange(n)
    a = np.asarray(a, dtype=np.int64)
    b = np.asarray(b, dtype=np.int64)
    if len(a):
        while True:
            la, lb = labels[a], labels[b]
            m = np.minimum(la, lb)
            new = labels.copy()
            np.minimum.at(new, a, m)
            np.minimum.at(new, b, m)
            # pointer jumping
            while True:
                jumped = new[new]
                if np.array_equal(jumped, new):
                    break
                new = jumped
            if np.array_equal(new, labels):
                break
            labels = new
    _, comp = np.unique(labels, return_inverse=True)
    return comp


# ---------------------------------------------------------------------------
# VOF results (ascii fields of interFoam)
# ---------------------------------------------------------------------------

def _read_foam_list(path, kind="scalar"):
    """The internalField of a volField, or the list of a polyMesh file."""
    with open(path) as f:
        text = f.read()
    text = _strip_comments(text)
    if kind != "mesh":
        m = re.search(r"internalField\s+(uniform|nonuniform)", text)
        if not m:
            raise DictError("%s: no internalField" % path)
        if m.group(1) == "uniform":
            raise DictError("%s: uniform internalField" % path)
        text = text[m.end():]
    else:
        text = text[text.index("}") + 1:]          # after FoamFile
    m = re.search(r"(\d+)\s*\(", text)
    n = int(m.group(1))
    body = text[m.end():]
    if kind == "vector":
        end = body.index(")\n)") if ")\n)" in body else body.rindex(")")
        vals = np.array(body[:end + 1].replace("(", " ").replace(")", " ")
                        .split(), dtype=float)
        return vals.reshape(-1, 3)[:n]
    end = body.index(")")
    vals = np.array(body[:end].split(), dtype=float)
    if len(vals) != n:
        raise DictError("%s: expected %d values, read %d"
                        % (path, n, len(vals)))
    return vals


def time_dirs(case):
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            out.append((t, d))
    return sorted(out)



def major_and_satellites(vol, nMembers, Ds):
    """Masks of the major drops (>= SATELLITE_FRACTION of the smaller
    drop's volume) and the satellites (smaller, of >= 2 cells/particles),
    the same test in both methods"""
    major = vol >= SATELLITE_FRACTION*math.pi/6*Ds**3
    return major, (~major) & (nMembers >= 2)


def extents(res, c, r, pad):
    """Axial extent (along x) and radial extent (twice the largest distance
    r from the axis) of the points c, each plus one cell or spacing pad"""
    if len(c):
        res["axial"] = float(c[:, 0].max() - c[:, 0].min() + pad)
        res["radial"] = float(2*r.max() + pad)
    else:
        res["axial"] = res["radial"] = 0.0

class VofCase:
    """Reads an interFoam case written by collisionCase (ascii): mesh
    connectivity, cell centres and volumes (postProcess writeCellCentres,
    writeCellVolumes at time 0) and alpha.water at each write."""

    def __init__(self, case, coll):
        self.case = case
        self.coll = coll
        mesh = os.path.join(case, "constant", "polyMesh")
        owner = _read_foam_list(os.path.join(mesh, "owner"), "mesh")
        neigh = _read_foam_list(os.path.join(mesh, "neighbour"), "mesh")
        self.owner = owner[:len(neigh)].astype(np.int64)
        self.neigh = neigh.astype(np.int64)
        self.C = _read_foam_list(os.path.join(case, "0", "C"), "vector")
        self.V = _read_foam_list(os.path.join(case, "0", "V"))
        self.nCells = len(self.V)
        if coll.headOn:
            self.volScale = 360.0/coll.wedgeAngle
        else:
            self.volScale = 2.0                       # symmetry plane z = 0
        self.h = coll.dx

    def alpha(self, tdir):
        return _read_foam_list(os.path.join(self.case, tdir, "alpha.water"))

    def analyse(self, tdir):
        a = self.alpha(tdir)
        liquid = a >= 0.5
        coll = self.coll
        res = {"liquidVolume": float(np.sum(a*self.V))*self.volScale}
        sel = liquid[self.owner] & liquid[self.neigh]
        idx = np.flatnonzero(liquid)
        remap = -np.ones(self.nCells, dtype=np.int64)
        remap[idx] = np.arange(len(idx))
        comp = connected_components(len(idx), remap[self.owner[sel]],
                                    remap[self.neigh[sel]])
        nComp = int(comp.max()) + 1 if len(idx) else 0
        vol = np.bincount(comp, weights=(a*self.V)[idx],
                          minlength=nComp)*self.volScale
        cells = np.bincount(comp, minlength=nComp)
        if not coll.headOn:
            # a region off the symmetry plane has a mirror image
            zmin = np.full(nComp, np.inf)
            np.minimum.at(zmin, comp, self.C[idx, 2])
            onPlane = zmin < self.h
            vol = np.where(onPlane, vol, vol/2)
            mult = np.where(onPlane, 1, 2)
        else:
            mult = np.ones(nComp, dtype=int)
        major, sat = major_and_satellites(vol, cells, coll.Ds)
        res["nMajor"] = int(np.sum(mult[major]))
        res["nSatellites"] = int(np.sum(mult[sat]))
        res["regionVolumes"] = sorted(vol.tolist(), reverse=True)
        if len(idx):
            # the liquid of the major drops
            keep = major[comp] if nComp else np.zeros(len(idx), bool)
            if not keep.any():
                keep = np.ones(len(idx), bool)
            c = self.C[idx][keep]
            if coll.headOn:
                # axisymmetric: the distance to the axis
                r = np.hypot(c[:, 1], c[:, 2])
            else:
                # the axis through the liquid's centroid (z = 0 by symmetry)
                w = (a*self.V)[idx][keep]
                yc = float(np.sum(w*c[:, 1])/np.sum(w))
                r = np.hypot(c[:, 1] - yc, c[:, 2])
            extents(res, c, r, self.h)
        else:
            extents(res, np.zeros((0, 3)), None, self.h)
        return res

    def history(self):
        rows = []
        for t, d in time_dirs(self.case):
            if os.path.isfile(os.path.join(self.case, d, "alpha.water")):
                r = self.analyse(d)
                r["time"] = t
                rows.append(r)
        return rows


# ---------------------------------------------------------------------------
# SPH results (ascii lagrangian cloud of sphDropletFoam)
# ---------------------------------------------------------------------------

_recRe = re.compile(r"\(\s*([^\s()]+)\s+([^\s()]+)\s+([^\s()]+)\s*\)\s+-?\d+")


def read_positions(path):
    with open(path, "rb") as f:
        head = f.read(4096)
    if b"format      binary" in head or re.search(rb"format\s+binary", head):
        raise DictError("%s: binary positions; the generated SPH case "
                        "writes ascii (writeFormat ascii)" % path)
    with open(path) as f:
        text = f.read()
    text = text[text.index("}") + 1:]
    recs = _recRe.findall(text)
    return np.array(recs, dtype=float).reshape(-1, 3)


class SphCase:
    """Reads an sphDropletFoam case written by collisionCase: the ascii cloud
    at each write (extents, own cluster count with the same major-drop rule
    as VOF) and the collisionOutcome summary."""

    def __init__(self, case, coll):
        self.case = case
        self.coll = coll
        self.dx = coll.sphSpacing
        self.link = 2*1.3*self.dx     # the kernel support, as collisionOutcome
        nL = coll.particlesPerDrop
        self.particleVolume = self.dx**3

    def clusters(self, x):
        n = len(x)
        r2 = self.link**2
        a, b = [], []
        # cell list of size link
        key = np.floor(x/self.link).astype(np.int64)
        key -= key.min(axis=0)
        dims = key.max(axis=0) + 1
        flat = (key[:, 0]*dims[1] + key[:, 1])*dims[2] + key[:, 2]
        order = np.argsort(flat, kind="stable")
        fs = flat[order]
        starts = {}
        uniq, first, counts = np.unique(fs, return_index=True,
                                        return_counts=True)
        lut = dict(zip(uniq.tolist(), zip(first.tolist(), counts.tolist())))
        for cell, (f0, cnt) in lut.items():
            i = order[f0:f0 + cnt]
            cz = cell % dims[2]
            cy = (cell // dims[2]) % dims[1]
            cx = cell // (dims[1]*dims[2])
            cand = []
            for ox in (-1, 0, 1):
                for oy in (-1, 0, 1):
                    for oz in (-1, 0, 1):
                        nx, ny, nz = cx + ox, cy + oy, cz + oz
                        if (nx < 0 or ny < 0 or nz < 0 or nx >= dims[0]
                                or ny >= dims[1] or nz >= dims[2]):
                            continue
                        k = (nx*dims[1] + ny)*dims[2] + nz
                        if k in lut:
                            g0, gc = lut[k]
                            cand.append(order[g0:g0 + gc])
            j = np.concatenate(cand)
            d2 = ((x[i][:, None, :] - x[j][None, :, :])**2).sum(axis=2)
            ii, jj = np.nonzero((d2 < r2))
            keep = i[ii] < j[jj]
            a.append(i[ii][keep])
            b.append(j[jj][keep])
        a = np.concatenate(a) if a else np.zeros(0, int)
        b = np.concatenate(b) if b else np.zeros(0, int)
        return connected_components(n, a, b)

    def analyse(self, x):
        coll = self.coll
        res = {}
        comp = self.clusters(x)
        nComp = int(comp.max()) + 1 if len(x) else 0
        cnt = np.bincount(comp, minlength=nComp)
        vol = cnt*self.particleVolume
        major, sat = major_and_satellites(vol, cnt, coll.Ds)
        res["nMajor"] = int(major.sum())
        res["nSatellites"] = int(sat.sum())
        res["nStrays"] = int(((~major) & (cnt < 2)).sum())
        res["regionVolumes"] = sorted(vol.tolist(), reverse=True)
        res["liquidVolume"] = float(len(x)*self.particleVolume)
        keep = major[comp] if len(x) else np.zeros(0, bool)
        c = x[keep]
        r = None
        if len(c):
            # the axis (parallel to x) through the centroid of the major
            # drops: particles that left the mesh can shift the rest
            yc, zc = c[:, 1].mean(), c[:, 2].mean()
            r = np.hypot(c[:, 1] - yc, c[:, 2] - zc)
        extents(res, c, r, self.dx)
        return res

    def history(self):
        rows = []
        for t, d in time_dirs(self.case):
            p = os.path.join(self.case, d, "lagrangian", "sphCloud",
                             "positions")
            if os.path.isfile(p):
                r = self.analyse(read_positions(p))
                r["time"] = t
                rows.append(r)
        return rows

    def outcome(self):
        """The collisionOutcome summary (regime, nDrops, ...), or None."""
        base = os.path.join(self.case, "postProcessing", "collisionOutcome")
        if not os.path.isdir(base):
            return None
        for t in sorted(os.listdir(base)):
            p = os.path.join(base, t, "outcome")
            if os.path.isfile(p):
                d = parse_foam_dict(p)
                return {k: " ".join(v) if isinstance(v, list) and
                        all(isinstance(s, str) for s in v) else v
                        for k, v in d.items() if k != "FoamFile"}
        return None
