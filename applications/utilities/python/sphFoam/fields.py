"""The ascii lists that sphDropletFoam writes, and the function objects'
.dat tables.

A list file is the FoamFile header and then either N ( ... ) of scalars,
vectors (x y z) or cloud positions ((x y z) cell), or the uniform N{value}."""
import os
import subprocess

import numpy as np


def readList(path):
    """The values of a lagrangian field: an (N,) or (N, k) array"""
    with open(path) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    head, _, rest = body.partition("(")
    if "{" in head:
        # uniform: N{value}
        n, v = body.split("{", 1)
        v = np.array(v.split("}")[0].strip("() ").split(), dtype=float)
        n = int(n.split()[-1])
        return np.tile(v, (n, 1)) if len(v) > 1 else np.full(n, v[0])
    n = int(head.split()[-1])
    end = rest.find("\n)")
    vals = np.array(rest[:end if end >= 0 else len(rest)]
                    .replace("(", " ").replace(")", " ").split(), dtype=float)
    if n and len(vals) % n:
        raise ValueError("%s: %d values for %d entries" % (path, len(vals), n))
    return vals.reshape(n, -1) if n and len(vals) > n else vals


def writeEntries(path, entries):
    """Replace the entries of a lagrangian list file by the given lines of
    text (e.g. "(x y z) cell" for positions), its header kept"""
    with open(path) as f:
        text = f.read()
    end = text.index("}", text.index("FoamFile")) + 1
    body = "".join(e + "\n" for e in entries)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text[:end] + "\n\n%d\n(\n%s)\n" % (len(entries), body))
    os.replace(tmp, path)


def writeVectors(path, values):
    """Replace the values of a lagrangian vector field, its header kept"""
    writeEntries(path, ["(%.17g %.17g %.17g)" % tuple(v) for v in values])


def timeDirs(case):
    """[(time, folder name)] of the time folders of a case, in order"""
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)):
            out.append((t, d))
    return sorted(out)


def lastTime(case):
    """The folder of the latest time after 0"""
    return [d for t, d in timeDirs(case) if t > 0][-1]


def cloudField(case, field, time=None):
    """A field of lagrangian/sphCloud at a time folder (default: the last);
    positions as (N, 3) points (the cell of each is dropped)"""
    v = readList(os.path.join(case, time or lastTime(case), "lagrangian",
                              "sphCloud", field))
    if field != "positions":
        return v
    return v[:, :3] if v.ndim == 2 else v.reshape(-1, 3)


def writeModelFields(run, times):
    """sphModelFields run once over the given time folders of a run"""
    try:
        r = subprocess.run(["sphModelFields", "-case", run,
                            "-time", ",".join(times)],
                           capture_output=True, text=True)
    except FileNotFoundError:
        raise SystemExit("sphModelFields is not on the PATH (./Allwmake, "
                         "then source etc/bashrc)")
    if r.returncode != 0:
        raise SystemExit("sphModelFields failed on %s:\n%s" % (run, r.stderr))


def modelFields(run, *names, time=None):
    """Fields of the cloud at a run's time folder (default: the last) after
    sphModelFields has written the models' quantities there (positions as
    (N, 3) points)"""
    time = time or lastTime(run)
    writeModelFields(run, [time])
    missing = [n for n in names if not os.path.isfile(
        os.path.join(run, time, "lagrangian", "sphCloud", n))]
    if missing:
        raise SystemExit("%s: sphModelFields wrote no %s (pPair and the "
                         "virials for a pairwiseForce run only)"
                         % (run, ", ".join(missing)))
    return [cloudField(run, n, time) for n in names]


def table(path, usecols=None):
    """A function object's .dat table (comment lines start with #); usecols
    picks numeric columns of a table that also holds words"""
    return np.loadtxt(path, comments="#", ndmin=2, usecols=usecols)
