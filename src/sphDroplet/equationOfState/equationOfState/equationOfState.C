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

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "equationOfState",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << "in entry 'model' of " << dict.name() << nl
          << exit(FatalIOError);
    }

    Info<< "Equation of state: " << modelType << endl;

    return autoPtr<equationOfState>(cstrIter()(dict));
}
