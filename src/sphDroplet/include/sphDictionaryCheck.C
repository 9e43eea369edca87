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


Foam::scalar Foam::sphTools::getInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const bool loIncluded,
    const scalar hi,
    const bool hiIncluded
)
{
    const scalar v = dict.getOrDefault<scalar>(key, deflt);
    const bool above = loIncluded ? v >= lo : v > lo;
    const bool below = hiIncluded ? v <= hi : v < hi;
    if (!(above && below))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name()
            << " must be in " << (loIncluded ? "[" : "(") << lo << ", " << hi
            << (hiIncluded ? "]" : ")") << ", but is " << v << nl
            << exit(FatalIOError);
    }
    return v;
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
