#include "colourKernelShape.H"
#include "mathematicalConstants.H"
#include "error.H"

Foam::surfaceTensions::colourKernelShape::colourKernelShape
(
    const sphKernel& k
)
:
    wendland_(k.type() == "wendlandC2"),
    invH_(1/k.h()),
    sigma_(0)
{
    const scalar h2 = sqr(k.h());
    const scalar h4 = sqr(h2);
    const scalar pi = constant::mathematical::pi;
    if (wendland_)
    {
        sigma_ = 21/(16*pi*pow3(k.h()));
        cF_ = -5*sigma_/h2;
        cdF_ = 3.75*sigma_/h4;
    }
    else if (k.type() == "cubicBSpline")
    {
        sigma_ = 1/(pi*pow3(k.h()));
        cW2_ = 0.25*sigma_;
        cF_ = sigma_/h2;
        cF2_ = -0.75*sigma_/h2;
        cdF_ = 1.125*sigma_/h4;
        cdF2_ = 0.375*sigma_/h4;
    }
    else
    {
        FatalErrorInFunction
            << "colourVariation: no closed form for the colour kernel "
            << k.type() << "; valid kernels: (wendlandC2 cubicBSpline)"
            << exit(FatalError);
    }

    // The closed forms against the kernel's own, on both sides of q = 1
    for (const scalar q : {0.0, 0.3, 0.7, 1.2, 1.7})
    {
        const scalar r = q*k.h();
        scalar W, F, dF;
        WFdF(sqr(r), W, F, dF);
        const scalar F0 = q > 0 ? k.dWdr(r)/r : F;
        // dF = dF/d(r^2) = (W'' - F)/(2 r^2)
        const scalar dF0 = q > 0 ? (k.d2Wdr2(r) - F0)/(2*sqr(r)) : dF;
        if
        (
            mag(W - k.W(r)) > 1e-12*k.W(0)
         || mag(F - F0) > 1e-12*mag(k.dWdr(k.h())/k.h())
         || mag(dF - dF0) > 1e-10*mag(k.d2Wdr2(0))/sqr(k.h())
        )
        {
            FatalErrorInFunction
                << "colourVariation: the closed form of " << k.type()
                << " differs from the kernel at q = " << q
                << exit(FatalError);
        }
    }
}
