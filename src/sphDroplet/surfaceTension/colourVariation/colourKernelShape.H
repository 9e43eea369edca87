/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::surfaceTensions::colourKernelShape

Description
    The colour kernel of colourVariation as closed forms of r^2, eight
    distances at a time: W, F = W'/r and dF/d(r^2), so that grad W = F r
    and the Hessian F I + 2 dF r r are those of the same function, and
    the force is the exact gradient of the energy. Every lane is zero
    outside the support, so a pack may run past the support's edge.
    Closed forms rather than a table: a table lookup is a gather per
    node, which the grid's loops cannot vectorise.

    Known kernels: wendlandC2 and cubicBSpline (checked against the
    kernel's own W and dW/dr when built).

SourceFiles
    colourKernelShape.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceTensions_colourKernelShape_H
#define surfaceTensions_colourKernelShape_H

#include "sphKernel.H"
#include "scalarPack.H"

namespace Foam
{
namespace surfaceTensions
{

class colourKernelShape
{
    bool wendland_ = false;
    scalar invH_ = 0;
    scalar sigma_ = 0;

    //- The closed forms' coefficients, set once: a division left in the
    //  loops is redone for every pack, since the compiler may not hoist
    //  one out of the kernel's branch
    scalar cW2_ = 0, cF_ = 0, cF2_ = 0, cdF_ = 0, cdF2_ = 0;

    //- q, and q bounded away from 0 for the 1/q of dF (whose term,
    //  2 dF (r.q) r, vanishes at r = 0)
    SPH_INLINE void qOf(const scalarPack r2, scalarPack& q, scalarPack& qd)
    const
    {
        q = sqrtLanes(r2)*invH_;
        const scalarPack qMin = scalarPack{} + scalar(1e-12);
        qd = select(q > qMin, q, qMin);
    }

    static SPH_INLINE scalarPack positive(const scalarPack a)
    {
        return select(a > scalar(0), a, scalarPack{});
    }


public:

    //- The shape of kernel k; FatalError for a kernel it does not know
    explicit colourKernelShape(const sphKernel& k);

    colourKernelShape() = default;

    //- W, F and dF/d(r^2)
    SPH_INLINE void WFdF
    (
        const scalarPack r2,
        scalarPack& W,
        scalarPack& F,
        scalarPack& dF
    ) const
    {
        scalarPack q, qd;
        qOf(r2, q, qd);
        if (wendland_)
        {
            // W = s (1 - q/2)^4 (2q + 1), F = -5 s (1 - q/2)^3/h^2
            const scalarPack b = positive(1 - 0.5*q);
            const scalarPack b2 = b*b;
            W = (sigma_*b2)*b2*(2*q + 1);
            F = cF_*b2*b;
            dF = cdF_*b2/qd;
            return;
        }
        // Cubic B-spline: W = s (1 - 3q^2/2 + 3q^3/4) below q = 1 and
        // s (2 - q)^3/4 from there to 2
        const scalarPack t = positive(2 - q);
        const maskPack inner = q < scalar(1);
        W = select
        (
            inner,
            sigma_*(1 - q*q*(1.5 - 0.75*q)),
            cW2_*t*t*t
        );
        F = select
        (
            inner,
            cF_*(2.25*q - 3),
            cF2_*t*t/qd
        );
        dF = select
        (
            inner,
            cdF_/qd,
            cdF2_*t*(2 + q)/(qd*qd*qd)
        );
    }

    //- The same for one distance
    void WFdF(const scalar r2, scalar& W, scalar& F, scalar& dF) const
    {
        scalarPack w, f, d;
        WFdF(scalarPack{} + r2, w, f, d);
        W = w[0];
        F = f[0];
        dF = d[0];
    }
};

} // End namespace surfaceTensions
} // End namespace Foam

#endif
