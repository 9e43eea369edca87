#include "dropShape.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(dropShape, 0);
    addToRunTimeSelectionTable(functionObject, dropShape, dictionary);
}
}


Foam::functionObjects::dropShape::dropShape
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict, "shape")
{
    writeColumns
    (
        "Time a b c centre_x centre_y centre_z massFraction nClusters"
    );
}


bool Foam::functionObjects::dropShape::execute()
{
    const sphCloudObject& obj = cloud();
    const List<sphCluster>& clusters = obj.clusters().clusters();
    if (clusters.empty())
    {
        return true;
    }

    const sphCluster& big = clusters[0];
    file()
        << time_.value() << tab
        << big.semiAxes.x() << tab << big.semiAxes.y() << tab
        << big.semiAxes.z() << tab
        << big.centre.x() << tab << big.centre.y() << tab
        << big.centre.z() << tab
        << big.mass/sum(obj.system().cloud().mass) << tab
        << clusters.size() << endl;

    return true;
}
