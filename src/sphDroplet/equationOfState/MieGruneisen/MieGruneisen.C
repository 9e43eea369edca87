#include "MieGruneisen.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(MieGruneisen, 0);
    addToRunTimeSelectionTable(equationOfState, MieGruneisen, dictionary);
}
}


Foam::equationsOfState::MieGruneisen::MieGruneisen(const dictionary& dict)
:
    equationOfState(dict),
    A1_(sphTools::getPositive(dict, "A1")),
    A2_(dict.get<scalar>("A2")),
    A3_(dict.get<scalar>("A3")),
    C1_(sphTools::getPositive(dict, "C1")),
    C2_(dict.get<scalar>("C2"))
{
    sphTools::checkKeywords
    (
        dict,
        {"model", "rho0", "A1", "A2", "A3", "C1", "C2"}
    );
}


Foam::scalar Foam::equationsOfState::MieGruneisen::p
(
    const scalar rho,
    const scalar
) const
{
    const scalar mu = rho/rho0_ - 1;
    if (mu > 0)
    {
        return mu*(A1_ + mu*(A2_ + mu*A3_));
    }
    return mu*(C1_ + mu*C2_);
}


Foam::scalar Foam::equationsOfState::MieGruneisen::c
(
    const scalar rho,
    const scalar
) const
{
    const scalar mu = rho/rho0_ - 1;
    const scalar dpdmu =
        (mu > 0)
      ? A1_ + mu*(2*A2_ + 3*mu*A3_)
      : C1_ + 2*mu*C2_;

    // dp/drho = dp/dmu / rho0; keep it positive in deep tension
    return sqrt(max(dpdmu, SMALL*C1_)/rho0_);
}
