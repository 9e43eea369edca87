/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphKernels::wendlandC2

Description
    Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012) in 3D, support 2h,
    q = r/h:

        W = 21/(16 pi h^3) * (1 - q/2)^4 (2q + 1)     0 <= q < 2

    It has no pairing instability, so it tolerates larger h/dx.

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_wendlandC2_H
#define sphKernels_wendlandC2_H

#include "sphKernel.H"

namespace Foam
{
namespace sphKernels
{

class wendlandC2
:
    public sphKernel
{
    //- Normalisation 21/(16 pi h^3)
    const scalar sigma_;

public:

    TypeName("wendlandC2");

    explicit wendlandC2(const scalar h);

    virtual ~wendlandC2() = default;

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
