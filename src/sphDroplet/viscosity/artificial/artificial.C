#include "artificial.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(artificial, 0);
    addToRunTimeSelectionTable(viscosityModel, artificial, dictionary);
}
}


Foam::viscosityModels::artificial::artificial(const dictionary& dict)
{
    sphTools::checkKeywords(dict, {"model", "alpha", "beta"});
    readAlphaBeta(dict, alpha_, beta_);
}
