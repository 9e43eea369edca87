// Entries that must be sub-dictionaries: a value in their place would be
// ignored (the optional models) or stop with a message naming no file
for
(
    const word& key
  : wordList
    ({
        "equationOfState", "densityReinitialisation", "XSPH",
        "artificialViscosity", "viscosity", "surfaceTension",
        "particleShifting", "runawayGuard"
    })
)
{
    if (sphProperties.found(key) && !sphProperties.isDict(key))
    {
        FatalIOErrorInFunction(sphProperties)
            << "Entry '" << key << "' in " << sphProperties.name()
            << " must be a sub-dictionary { ... }" << nl
            << exit(FatalIOError);
    }
}
if (dropletProperties.found("drops") && !dropletProperties.isDict("drops"))
{
    FatalIOErrorInFunction(dropletProperties)
        << "Entry 'drops' in " << dropletProperties.name()
        << " must be a sub-dictionary { ... }" << nl
        << exit(FatalIOError);
}

// Function objects: OpenFOAM skips one of an unknown type with a warning;
// here it stops the run before anything is written
{
    const dictionary& controlDict = runTime.controlDict();
    if (controlDict.found("functions") && !controlDict.isDict("functions"))
    {
        FatalIOErrorInFunction(controlDict)
            << "Entry 'functions' in " << controlDict.name()
            << " must be a sub-dictionary { ... }" << nl
            << exit(FatalIOError);
    }
    const dictionary* functionsPtr = controlDict.findDict("functions");
    if (functionsPtr)
    {
        for (const entry& e : *functionsPtr)
        {
            if (!e.isDict())
            {
                continue;
            }
            const dictionary& foDict = e.dict();
            const word type(foDict.get<word>("type"));
            runTime.libs().open
            (
                foDict,
                "libs",
                functionObject::dictionaryConstructorTablePtr_
            );
            if (!functionObject::dictionaryConstructorTablePtr_->found(type))
            {
                FatalIOErrorInLookup
                (
                    foDict,
                    "function object",
                    type,
                    *functionObject::dictionaryConstructorTablePtr_
                )   << "in entry 'functions/" << e.keyword() << "/type' of "
                    << controlDict.name() << nl
                    << exit(FatalIOError);
            }
        }
    }
}
