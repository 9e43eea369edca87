"""The cubic B-spline of src/sphDroplet/kernels/cubicBSpline, for the
lattice sums of checkPairPressure --lattice (no run to read)"""
import numpy as np


def cubic(q):
    """W and dW/dq of the cubic B-spline, without 1/(pi h^3)"""
    W = np.where(q < 1, 1 - 1.5*q**2 + 0.75*q**3,
                 np.where(q < 2, 0.25*(2 - q)**3, 0))
    dW = np.where(q < 1, -3*q + 2.25*q**2,
                  np.where(q < 2, -0.75*(2 - q)**2, 0))
    return W, dW
