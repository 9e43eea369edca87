#include "equationOfState.H"
#include "sphDictionaryCheck.H"

namespace Foam
{
    defineTypeNameAndDebug(equationOfState, 0);
    defineRunTimeSelectionTable(equationOfState, dictionary);
}


Foam::equationOfState::equationOfState(const dictionary& dict)
:
    rho0_(sphTools::getPositive(dict, "rho0"))
{}


Foam::autoPtr<Foam::equationOfState> Foam::equationOfState::New
(
    const dictionary& dict
)
{
    const word modelType(dict.get<word>("model"));

    auto cstr = sphTools::lookupModel
    (
        *dictionaryConstructorTablePtr_,
        dict,
        "equationOfState",
        "model",
        modelType
    );

    Info<< "Equation of state: " << modelType << endl;

    return autoPtr<equationOfState>(cstr(dict));
}
