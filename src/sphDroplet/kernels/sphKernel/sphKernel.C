#include "sphKernel.H"
#include "mathematicalConstants.H"

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dictionary);
}


Foam::sphKernel::sphKernel(const scalar h)
:
    h_(h),
    table_(),
    rSupport2_(0),
    tableScale_(0),
    halfSpaceColour_()
{}


void Foam::sphKernel::buildTable()
{
    const scalar rs = rSupport();
    rSupport2_ = rs*rs;
    tableScale_ = nTable_/rs;

    scalarList tW(nTable_ + 2);
    scalarList tF(nTable_ + 2);
    forAll(tW, k)
    {
        const scalar r = min(k, nTable_)/tableScale_;
        tW[k] = (k >= nTable_) ? 0 : W(r);

        // F = (1/r) dW/dr is finite at r = 0 for smooth kernels: use the
        // limit from a small radius
        const scalar rr = max(r, 1e-6*h_);
        tF[k] = (k >= nTable_) ? 0 : dWdr(rr)/rr;
    }

    table_.resize(nTable_ + 1);
    for (label k = 0; k <= nTable_; ++k)
    {
        table_[k] = tableEntry{tW[k], tF[k], tW[k+1] - tW[k], tF[k+1] - tF[k]};
    }

    buildHalfSpaceTable();
}


void Foam::sphKernel::buildHalfSpaceTable()
{
    // 1D marginal w1(z) = 2 pi int_z^rs W(r) r dr (trapezoidal, from the
    // support inwards), then C(d) = 1/2 + int_0^d w1 dz
    const label nz = 2000;
    const scalar rs = rSupport();
    const scalar dz = rs/nz;
    scalarList w1(nz + 1, Zero);
    for (label k = nz - 1; k >= 0; --k)
    {
        const scalar r0 = k*dz, r1 = (k + 1)*dz;
        w1[k] = w1[k+1]
          + constant::mathematical::pi*dz*(W(r0)*r0 + W(r1)*r1);
    }
    halfSpaceColour_.setSize(nz + 1);
    halfSpaceColour_[0] = 0.5;
    for (label k = 1; k <= nz; ++k)
    {
        halfSpaceColour_[k] = halfSpaceColour_[k-1] + 0.5*dz*(w1[k-1] + w1[k]);
    }
}


Foam::scalar Foam::sphKernel::halfSpaceDepth(const scalar C) const
{
    // The colour outside at height z is 1 - C(z): the table serves both sides
    const scalar sign = (C < 0.5) ? -1 : 1;
    const scalar c = (C < 0.5) ? 1 - C : C;
    const scalarList& t = halfSpaceColour_;
    const label nz = t.size() - 1;
    if (c >= t[nz])
    {
        return sign*rSupport();
    }
    // Monotone table: bisection for the interval holding c
    label lo = 0, hi = nz;
    while (hi - lo > 1)
    {
        const label mid = (lo + hi)/2;
        (t[mid] <= c ? lo : hi) = mid;
    }
    const scalar f = (c - t[lo])/max(t[hi] - t[lo], VSMALL);
    return sign*(lo + f)*rSupport()/nz;
}
