/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    cos(theta) for 0 <= theta < 2 pi, written once for a scalar and for a
    pack of 8 (scalarPack.H), with the same IEEE operations, so that the
    pairwise force's pair loop in packs and its scalar calibration agree bit
    for bit on every instruction set. The pair loop cannot call std::cos
    lane by lane without losing the packs.

    The argument is reduced to |y| <= pi/4 about the nearest multiple k of
    pi/2 (pi/2 in two parts, Cody and Waite), and cos or sin of y is taken
    from fdlibm's polynomials (k_cos.c, k_sin.c; error below 1 ulp there).
    The nearest integer is taken by adding and subtracting 2^52, which the
    project's flags (no -ffast-math) leave in place.

\*---------------------------------------------------------------------------*/

#ifndef pairCosine_H
#define pairCosine_H

#include "scalarPack.H"

namespace Foam
{

//- cos(theta), 0 <= theta < 2 pi; T a scalar or a scalarPack
template<class T>
SPH_INLINE T pairCosine(const T theta)
{
    const scalar twoByPi = 6.36619772367581382433e-01;
    const scalar pio2Hi = 1.57079632673412561417e+00;   // the first 33 bits
    const scalar pio2Lo = 6.07710050650619224932e-11;   // pi/2 - pio2Hi
    const scalar round = 4503599627370496.0;            // 2^52

    const T k = (theta*twoByPi + round) - round;
    const T y = (theta - k*pio2Hi) - k*pio2Lo;
    const T z = y*y;

    // fdlibm's __kernel_cos and __kernel_sin without their tails
    const T rc =
        z*(4.16666666666666019037e-02 + z*(-1.38888888888741095749e-03
      + z*(2.48015872894767294178e-05 + z*(-2.75573143513906633035e-07
      + z*(2.08757232129817482790e-09 + z*-1.13596475577881948265e-11)))));
    const T hz = 0.5*z;
    const T w = 1.0 - hz;
    const T c = w + (((1.0 - w) - hz) + z*rc);

    const T rs =
        8.33333333332248946124e-03 + z*(-1.98412698298579493134e-04
      + z*(2.75573137070700676789e-06 + z*(-2.50507602534068634195e-08
      + z*1.58969099521155010221e-10)));
    const T s = y + z*y*(-1.66666666666666324348e-01 + z*rs);

    // Quadrants 0..3: cos y, -sin y, -cos y, sin y
    const T odd = (k == 1.0) | (k == 3.0) ? s : c;
    return (k == 1.0) | (k == 2.0) ? -odd : odd;
}

} // End namespace Foam

#endif
