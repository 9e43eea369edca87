/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    Checks that a dictionary holds only known keywords, so that a misspelt
    optional entry is reported instead of being silently ignored.

\*---------------------------------------------------------------------------*/

#ifndef sphDictionaryCheck_H
#define sphDictionaryCheck_H

#include "dictionary.H"
#include "wordList.H"
#include "error.H"

namespace Foam
{
namespace sphTools
{

//- FatalIOError naming the dictionary and the entry when a keyword of dict
//  is not in the list of allowed keywords
void checkKeywords(const dictionary& dict, const wordList& allowed);

//- Read a strictly positive scalar, or FatalIOError naming the entry
scalar getPositive(const dictionary& dict, const word& key);

//- Read a positive scalar with a default, or FatalIOError naming the entry
scalar getPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
);

//- Read a scalar with a default that must lie between lo and hi (each end
//  included or not), or FatalIOError naming the entry and the interval
scalar getInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const bool loIncluded,
    const scalar hi,
    const bool hiIncluded
);

//- Read a positive scalar; if absent, the default of water, logged with
//  its unit
scalar getPositiveOrWater
(
    const dictionary& dict,
    const word& key,
    const scalar water,
    const string& unit
);

//- The constructor of the model named modelName in a run-time selection
//  table, or FatalIOError naming dict, the entry and the valid models
template<class Table>
typename Table::mapped_type lookupModel
(
    const Table& table,
    const dictionary& dict,
    const word& family,
    const word& entryName,
    const word& modelName
)
{
    auto cstrIter = table.cfind(modelName);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, family, modelName, table)
            << "in entry '" << entryName << "' of " << dict.name() << nl
            << exit(FatalIOError);
    }
    return cstrIter();
}

} // End namespace sphTools
} // End namespace Foam

#endif
