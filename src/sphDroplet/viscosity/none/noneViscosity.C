#include "noneViscosity.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(noneViscosity, 0);
    addToRunTimeSelectionTable(viscosityModel, noneViscosity, dictionary);
}
}


Foam::viscosityModels::noneViscosity::noneViscosity(const dictionary& dict)
{
    sphTools::checkKeywords(dict, {"model"});
}
