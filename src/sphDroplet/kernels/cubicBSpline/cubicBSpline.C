#include "cubicBSpline.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(cubicBSpline, 0);
    addToRunTimeSelectionTable(sphKernel, cubicBSpline, dictionary);
}
}


Foam::sphKernels::cubicBSpline::cubicBSpline(const scalar h)
:
    sphKernel(h),
    sigma_(1.0/(constant::mathematical::pi*pow3(h)))
{}


Foam::scalar Foam::sphKernels::cubicBSpline::W(const scalar r) const
{
    const scalar q = r/h();
    if (q < 1)
    {
        return sigma_*(1 - 1.5*q*q + 0.75*q*q*q);
    }
    if (q < 2)
    {
        return sigma_*0.25*pow3(2 - q);
    }
    return 0;
}


Foam::scalar Foam::sphKernels::cubicBSpline::dWdr(const scalar r) const
{
    const scalar q = r/h();
    if (q < 1)
    {
        return sigma_/h()*(-3*q + 2.25*q*q);
    }
    if (q < 2)
    {
        return -sigma_/h()*0.75*sqr(2 - q);
    }
    return 0;
}


Foam::scalar Foam::sphKernels::cubicBSpline::d2Wdr2(const scalar r) const
{
    const scalar q = r/h();
    if (q < 1)
    {
        return sigma_/sqr(h())*(-3 + 4.5*q);
    }
    if (q < 2)
    {
        return sigma_/sqr(h())*1.5*(2 - q);
    }
    return 0;
}
