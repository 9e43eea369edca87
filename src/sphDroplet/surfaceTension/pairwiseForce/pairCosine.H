/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    cos(sqrt(z)) for 0 <= z <= (3 pi/2)^2, written once for a scalar and for
    a pack of 8 (scalarPack.H), with the same IEEE operations, so that the
    pairwise force's pair loop in packs and its scalar calibration agree bit
    for bit on every instruction set.

    The cosine is even, so it is a polynomial in z = theta^2, and the loop
    takes it from r^2 without a root, a range reduction or a choice between
    quadrants: a Chebyshev fit of degree 12 in z over the force's range
    (error 2e-17 in exact arithmetic; 5e-15 in doubles, from the
    alternating terms). A reduction to a quadrant with two polynomials, as
    fdlibm takes it, costs the loop much more (README.md, Performance).

\*---------------------------------------------------------------------------*/

#ifndef pairCosine_H
#define pairCosine_H

#include "scalarPack.H"

namespace Foam
{

//- cos(sqrt(z)), 0 <= z <= (3 pi/2)^2; T a scalar or a scalarPack
template<class T>
SPH_INLINE T pairCosineOfSquare(const T z)
{
    return
        1.0 + z*(-4.99999999999999722e-01 + z*(4.16666666666659150e-02
      + z*(-1.38888888888814691e-03 + z*(2.48015873012049441e-05
      + z*(-2.75573192122564672e-07 + z*(2.08767567568116321e-09
      + z*(-1.14707425459284933e-11 + z*(4.77944971547481574e-14
      + z*(-1.56174881833007421e-16 + z*(4.10307144824126050e-19
      + z*(-8.69832184695059151e-22 + z*1.28945951139384494e-24)))))))))));
}

} // End namespace Foam

#endif
