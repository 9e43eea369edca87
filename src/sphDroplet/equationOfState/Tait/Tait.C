#include "Tait.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(Tait, 0);
    addToRunTimeSelectionTable(equationOfState, Tait, dictionary);
}
}


Foam::equationsOfState::Tait::Tait(const dictionary& dict)
:
    equationOfState(dict),
    c0_(sphTools::getPositive(dict, "c0")),
    gamma_(sphTools::getPositive(dict, "gamma")),
    B_(rho0_*sqr(c0_)/gamma_)
{
    sphTools::checkKeywords(dict, {"model", "rho0", "c0", "gamma"});
}


Foam::scalar Foam::equationsOfState::Tait::p
(
    const scalar rho,
    const scalar
) const
{
    return B_*(pow(rho/rho0_, gamma_) - 1);
}


Foam::scalar Foam::equationsOfState::Tait::c
(
    const scalar rho,
    const scalar
) const
{
    return c0_*pow(max(rho/rho0_, SMALL), 0.5*(gamma_ - 1));
}
