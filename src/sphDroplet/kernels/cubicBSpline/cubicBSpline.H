/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphKernels::cubicBSpline

Description
    Cubic B-spline kernel (Monaghan & Lattanzio 1985), the paper's kernel.
    In 3D, with q = r/h and support 2h:

        W = 1/(pi h^3) * (1 - 3/2 q^2 + 3/4 q^3)     0 <= q < 1
            1/(pi h^3) * 1/4 (2 - q)^3              1 <= q < 2

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_cubicBSpline_H
#define sphKernels_cubicBSpline_H

#include "sphKernel.H"

namespace Foam
{
namespace sphKernels
{

class cubicBSpline
:
    public sphKernel
{
    //- Normalisation 1/(pi h^3)
    const scalar sigma_;

public:

    TypeName("cubicBSpline");

    explicit cubicBSpline(const scalar h);

    virtual ~cubicBSpline() = default;

    virtual scalar supportFactor() const
    {
        return 2;
    }

    virtual scalar W(const scalar r) const;

    virtual scalar dWdr(const scalar r) const;

    virtual scalar d2Wdr2(const scalar r) const;
};

} // End namespace sphKernels
} // End namespace Foam

#endif
