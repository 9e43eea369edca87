"""What the check scripts of tutorials/sphDropletFoam/validation share:
their command line and verdict, a case's constants, the fields
sphModelFields writes on each run's particles, and the Laplace pressure of
a static drop run (checkLaplace, checkConvergence)."""
import glob
import os
import sys

import numpy as np

from . import fields, foamDict

# The constants the scripts read: name -> (dictionary in constant/, entry)
CONSTANTS = {"sigma": ("sphProperties", "surfaceTension/sigma"),
             "rho0": ("sphProperties", "equationOfState/rho0"),
             "c0": ("sphProperties", "equationOfState/c0"),
             "mu": ("sphProperties", "viscosity/mu"),
             "alpha": ("sphProperties", "artificialViscosity/alpha"),
             "hByDx": ("sphProperties", "hByDx"),
             "spacing": ("dropletProperties", "spacing")}


def constants(case, *names):
    """The values of the constants names (CONSTANTS) of a case"""
    return [foamDict.scalar(os.path.join(case, "constant", CONSTANTS[n][0]),
                            CONSTANTS[n][1]) for n in names]


def commandLine(argv, **defaults):
    """The first argument that is not an option, then the number given as
    --name value for each name of defaults (or its default)"""
    first = [a for a in argv[1:] if not a.startswith("--")][0]
    return [first] + [float(argv[argv.index("--" + k) + 1]) if "--" + k in argv
                      else d for k, d in defaults.items()]


def verdict(name, ok, detail=""):
    """Print 'name: passed' (or FAILED) and exit with 0 (or 1)"""
    print("%s: %s%s" % (name, "passed" if ok else "FAILED", detail))
    sys.exit(0 if ok else 1)


def modelRuns(runs, *names):
    """For each run: the run, its spacing dx, the positions of the last
    particles about their centre of mass, their drop's radius from the
    volume N dx^3, and the fields names that sphModelFields writes there"""
    for run in runs:
        dx, = constants(run, "spacing")
        x, *values = fields.modelFields(run, "positions", *names)
        R = (3*len(x)*dx**3/(4*np.pi))**(1/3)
        yield run, dx, x - x.mean(0), R, values


def measure(run):
    """The Laplace pressure of a static drop run as the validation README
    describes it: model, sigma, R, dx, dp, 2 sigma/R, relative error,
    max |U|, scatter of the relative error"""
    model = foamDict.word(os.path.join(run, "constant/sphProperties"),
                          "surfaceTension/model")
    sigma, dx = constants(run, "sigma", "spacing")
    d = fields.table(os.path.join(
        run, "postProcessing/laplacePressure/0/laplacePressure.dat"))
    t, p, R = d[:, 0], d[:, 1], d[:, 2]
    m = t >= 0.5*t[-1]
    dp, Rm = p[m].mean(), R[m].mean()
    theory = 2*sigma/Rm
    quarters = [q.mean() for q in np.array_split(p[m], 4)]
    scatter = 0.5*(max(quarters) - min(quarters))/theory
    umax = np.sqrt((fields.cloudField(run, "U")**2).sum(axis=1)).max()
    return model, sigma, Rm, dx, dp, theory, dp/theory - 1, umax, scatter


def survey(argv, key=None):
    """checkLaplace's and checkConvergence's command line, <folder of runs>
    [--tolerance 0.03]: prints the table of the folder's runs (by name, or
    sorted by key); returns them, the folder and the tolerance"""
    folder, tol = commandLine(argv, tolerance=0.03)
    runs = [measure(r) for r in sorted(glob.glob(os.path.join(folder, "*")))]
    if key:
        runs.sort(key=key)
    if runs:
        print("%14s %8s %8s %6s %12s %12s %8s %8s %14s" % (
            "model", "sigma", "R[mm]", "R/dx", "dp[Pa]", "2sigma/R", "error",
            "scatter", "max|U|[m/s]"))
    for model, sigma, Rm, dx, dp, theory, err, umax, scatter in runs:
        print("%14s %8.4g %8.4g %6.1f %12.2f %12.2f %+7.2f%% %7.2f%% %14.3e" % (
            model, sigma, Rm*1e3, Rm/dx, dp, theory, 100*err, 100*scatter, umax))
    return runs, folder, tol
