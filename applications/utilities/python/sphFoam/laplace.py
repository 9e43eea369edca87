"""The Laplace pressure of a static drop run (validation/staticDrop): the
centre pressure of laplacePressure.dat averaged over the second half of the
run against 2 sigma/R, with its scatter (half the range of the means of
the window's four quarters, relative to 2 sigma/R) and the largest speed
at the end. Used by checkLaplace and checkConvergence."""
import glob
import os

import numpy as np

from . import fields, foamDict


def measure(run):
    """model, sigma, R, dx, measured dp, 2 sigma/R, relative error, max |U|,
    scatter of the relative error"""
    props = os.path.join(run, "constant/sphProperties")
    sigma = foamDict.scalar(props, "surfaceTension/sigma")
    model = foamDict.word(props, "surfaceTension/model")
    dx = foamDict.scalar(os.path.join(run, "constant/dropletProperties"),
                         "spacing")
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


HEADER = "%14s %8s %8s %6s %12s %12s %8s %8s %14s" % (
    "model", "sigma", "R[mm]", "R/dx", "dp[Pa]", "2sigma/R", "error",
    "scatter", "max|U|[m/s]")


def row(r):
    model, sigma, Rm, dx, dp, theory, err, umax, scatter = r
    return "%14s %8.4g %8.4g %6.1f %12.2f %12.2f %+7.2f%% %7.2f%% %14.3e" % (
        model, sigma, Rm*1e3, Rm/dx, dp, theory, 100*err, 100*scatter, umax)


def survey(argv, key=None):
    """The command line of checkLaplace and checkConvergence, <folder of
    runs> [--tolerance 0.03]: prints the measurements of the folder's runs
    (by name, or sorted by key) as a table; returns them, the folder and
    the tolerance"""
    folder = [a for a in argv[1:] if not a.startswith("--")][0]
    tol = (float(argv[argv.index("--tolerance") + 1])
           if "--tolerance" in argv else 0.03)
    runs = [measure(r) for r in sorted(glob.glob(os.path.join(folder, "*")))]
    if key:
        runs.sort(key=key)
    if runs:
        print(HEADER)
        print("\n".join(row(r) for r in runs))
    return runs, folder, tol
