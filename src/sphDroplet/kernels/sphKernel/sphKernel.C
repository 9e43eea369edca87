#include "sphKernel.H"

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dictionary);
}


Foam::sphKernel::sphKernel(const scalar h)
:
    h_(h),
    tableW_(),
    tableF_(),
    rSupport2_(0),
    tableScale_(0)
{}


void Foam::sphKernel::buildTable()
{
    const scalar rs = rSupport();
    rSupport2_ = rs*rs;
    tableScale_ = nTable_/rs;

    tableW_.setSize(nTable_ + 2);
    tableF_.setSize(nTable_ + 2);

    forAll(tableW_, k)
    {
        const scalar r = min(k, nTable_)/tableScale_;
        tableW_[k] = (k >= nTable_) ? 0 : W(r);

        // F = (1/r) dW/dr is finite at r = 0 for smooth kernels: use the
        // limit from a small radius
        const scalar rr = max(r, 1e-6*h_);
        tableF_[k] = (k >= nTable_) ? 0 : dWdr(rr)/rr;
    }
}
