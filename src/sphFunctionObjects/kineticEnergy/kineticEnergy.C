#include "kineticEnergy.H"
#include "kineticEnergySplit.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(kineticEnergy, 0);
    addToRunTimeSelectionTable(functionObject, kineticEnergy, dictionary);
}
}


Foam::functionObjects::kineticEnergy::kineticEnergy
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict, "kineticEnergy", wordList())
{
    writeColumns("Time kinetic resolved fluctuation fluctuationFraction   [J]");
}


bool Foam::functionObjects::kineticEnergy::execute()
{
    const sphCloudObject& obj = cloud();
    if (!obj.gather())
    {
        return true;
    }
    const sphParticles& c = obj.cloud();
    const kineticEnergySplit k = kineticEnergySplit::of
    (
        c.x, c.U, c.mass, c.rho, obj.system().kernel()
    );

    file()
        << time_.value() << tab << k.total << tab << k.resolved << tab
        << k.fluctuation << tab
        << (k.total > 0 ? k.fluctuation/k.total : scalar(0)) << endl;

    return true;
}
