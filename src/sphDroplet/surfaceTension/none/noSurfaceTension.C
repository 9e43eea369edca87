#include "noSurfaceTension.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace surfaceTensions
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(surfaceTension, none, dictionary);
}
}


Foam::surfaceTensions::none::none(const dictionary& dict)
:
    surfaceTension(dict)
{
    sphTools::checkKeywords(dict, {"model", "sigma"});
    sigma_ = 0;
}
