#include "wendlandC2.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(wendlandC2, 0);
    addToRunTimeSelectionTable(sphKernel, wendlandC2, dictionary);
}
}


Foam::sphKernels::wendlandC2::wendlandC2(const scalar h)
:
    sphKernel(h),
    sigma_(21.0/(16.0*constant::mathematical::pi*pow3(h)))
{}


Foam::scalar Foam::sphKernels::wendlandC2::W(const scalar r) const
{
    const scalar q = r/h();
    if (q < 2)
    {
        return sigma_*pow4(1 - 0.5*q)*(2*q + 1);
    }
    return 0;
}


Foam::scalar Foam::sphKernels::wendlandC2::dWdr(const scalar r) const
{
    // d/dq [(1 - q/2)^4 (2q + 1)] = -5 q (1 - q/2)^3
    const scalar q = r/h();
    if (q < 2)
    {
        return -sigma_/h()*5*q*pow3(1 - 0.5*q);
    }
    return 0;
}


Foam::scalar Foam::sphKernels::wendlandC2::d2Wdr2(const scalar r) const
{
    // d/dq [-5 q (1 - q/2)^3] = -5 (1 - q/2)^2 (1 - 2q)
    const scalar q = r/h();
    if (q < 2)
    {
        return -sigma_/sqr(h())*5*sqr(1 - 0.5*q)*(1 - 2*q);
    }
    return 0;
}
