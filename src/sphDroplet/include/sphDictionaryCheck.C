#include "sphDictionaryCheck.H"

#include <cmath>

void Foam::sphTools::checkKeywords(const dictionary& dict, const wordList& allowed)
{
    for (const entry& e : dict)
    {
        const word key(e.keyword());
        if (key == "FoamFile" || key.empty() || key[0] == '#')
        {
            continue;
        }
        if (!allowed.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << key << "' in dictionary "
                << dict.name() << nl
                << "Valid entries are " << allowed << nl
                << exit(FatalIOError);
        }
    }
}


Foam::scalar Foam::sphTools::getPositive(const dictionary& dict, const word& key)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value > 0) || !std::isfinite(value))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " must be positive and finite, but is " << value << nl
            << exit(FatalIOError);
    }
    return value;
}


Foam::scalar Foam::sphTools::getPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    return dict.found(key) ? getPositive(dict, key) : deflt;
}


Foam::scalar Foam::sphTools::getPositiveOrWater
(
    const dictionary& dict,
    const word& key,
    const scalar water,
    const string& unit
)
{
    if (dict.found(key))
    {
        return getPositive(dict, key);
    }
    Info<< "No entry '" << key << "' in " << dict.name() << ", water: "
        << key << " = " << water << " " << unit.c_str() << endl;
    return water;
}
