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
    sphFunctionObject(name, runTime, dict, "shape", wordList())
{
    writeColumns
    (
        "Time a b c centre_x centre_y centre_z massFraction nClusters "
        "a_x a_y a_z"
    );
}


bool Foam::functionObjects::dropShape::execute()
{
    const sphCloudObject& obj = cloud();
    if (!obj.gather())
    {
        return true;
    }
    const List<sphCluster>& clusters = obj.clusters().clusters();
    if (clusters.empty())
    {
        return true;
    }

    const sphCluster& big = clusters[0];

    // Semi-axes along the fixed x, y and z: sqrt(5 var), with the variance
    // along e_d of the ellipsoid sum_k a_k^2 (axis_k . e_d)^2/5. Unlike the
    // sorted principal axes they follow an oscillation through the sphere.
    vector aFixed(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        scalar v = 0;
        for (direction k = 0; k < 3; ++k)
        {
            v += sqr(big.semiAxes[k]*big.axes(k, d));
        }
        aFixed[d] = Foam::sqrt(v);
    }

    file()
        << time_.value() << tab
        << big.semiAxes.x() << tab << big.semiAxes.y() << tab
        << big.semiAxes.z() << tab
        << big.centre.x() << tab << big.centre.y() << tab
        << big.centre.z() << tab
        << big.mass/sum(obj.cloud().mass) << tab
        << clusters.size() << tab
        << aFixed.x() << tab << aFixed.y() << tab << aFixed.z() << endl;

    return true;
}
