#include "Tait.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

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
    B_(rho0_*sqr(c0_)/gamma_),
    clip_(dict.found("pMin")),
    pMin_(dict.getOrDefault<scalar>("pMin", 0))
{
    sphTools::checkKeywords(dict, {"model", "rho0", "c0", "gamma", "pMin"});
    if (clip_ && !(pMin_ <= 0 && std::isfinite(pMin_)))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'pMin' in dictionary " << dict.name()
            << " must be finite and <= 0 (the pressure at rho0 is 0), but is "
            << pMin_ << nl
            << exit(FatalIOError);
    }
    if (clip_)
    {
        Info<< "Tait: pressure clipped at pMin = " << pMin_ << " Pa" << endl;
    }
}


Foam::scalar Foam::equationsOfState::Tait::p
(
    const scalar rho,
    const scalar
) const
{
    const scalar p = B_*(pow(rho/rho0_, gamma_) - 1);
    // (written so that a NaN passes through to the runaway guard)
    return (clip_ && p < pMin_) ? pMin_ : p;
}


Foam::scalar Foam::equationsOfState::Tait::c
(
    const scalar rho,
    const scalar
) const
{
    return c0_*pow(max(rho/rho0_, SMALL), 0.5*(gamma_ - 1));
}
