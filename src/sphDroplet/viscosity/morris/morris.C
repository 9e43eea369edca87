#include "morris.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(morris, 0);
    addToRunTimeSelectionTable(viscosityModel, morris, dictionary);
}
}


Foam::viscosityModels::morris::morris(const dictionary& dict)
{
    sphTools::checkKeywords(dict, {"model", "mu"});
    if (dict.found("mu"))
    {
        mu_ = sphTools::getPositive(dict, "mu");
    }
    else
    {
        mu_ = muWater;
        Info<< "viscosity: no entry 'mu' in " << dict.name()
            << ", water: mu = " << mu_ << " Pa s" << endl;
    }
}
