#include "noReinitialisation.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityReinitialisations
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(densityReinitialisation, none, dictionary);
}
}


Foam::densityReinitialisations::none::none(const dictionary& dict)
:
    densityReinitialisation(dict)
{}
