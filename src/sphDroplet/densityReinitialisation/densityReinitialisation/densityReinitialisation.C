#include "densityReinitialisation.H"
#include "sphDictionaryCheck.H"

namespace Foam
{
    defineTypeNameAndDebug(densityReinitialisation, 0);
    defineRunTimeSelectionTable(densityReinitialisation, dictionary);
}


Foam::densityReinitialisation::densityReinitialisation(const dictionary& dict)
:
    interval_(dict.getOrDefault<label>("interval", 0))
{
    sphTools::checkKeywords(dict, {"model", "interval"});

    if (interval_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'interval' in " << dict.name()
            << " must be >= 0, but is " << interval_ << nl
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::densityReinitialisation>
Foam::densityReinitialisation::New(const dictionary& dict)
{
    const word modelType(dict.get<word>("model"));

    auto cstr = sphTools::lookupModel
    (
        *dictionaryConstructorTablePtr_,
        dict,
        "densityReinitialisation",
        "model",
        modelType
    );

    autoPtr<densityReinitialisation> modelPtr(cstr(dict));

    Info<< "Density re-initialisation: " << modelType;
    if (modelPtr->interval() > 0)
    {
        Info<< " every " << modelPtr->interval() << " steps";
    }
    Info<< endl;

    return modelPtr;
}
