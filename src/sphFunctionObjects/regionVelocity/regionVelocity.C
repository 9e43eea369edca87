#include "regionVelocity.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(regionVelocity, 0);
    addToRunTimeSelectionTable(functionObject, regionVelocity, dictionary);
}
}

namespace
{

struct speedStats
{
    Foam::scalar sum = 0, max = 0;
    Foam::label n = 0;

    void add(const Foam::scalar s)
    {
        sum += s;
        max = Foam::max(max, s);
        ++n;
    }

    Foam::scalar mean() const
    {
        return n ? sum/n : 0;
    }
};

} // End anonymous namespace


Foam::functionObjects::regionVelocity::regionVelocity
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject
    (
        name, runTime, dict, "regionVelocity",
        {"contactWidth", "interiorFraction", "edgeFraction"}
    ),
    contactWidth_(dict.getOrDefault<scalar>("contactWidth", -1)),
    interiorFraction_(dict.getOrDefault<scalar>("interiorFraction", 0.5)),
    edgeFraction_(dict.getOrDefault<scalar>("edgeFraction", 0.8))
{
    writeColumns
    (
        "Time contactMean contactMax nContact interiorMean interiorMax "
        "nInterior edgeMean edgeMax nEdge   [m/s]"
    );
}


bool Foam::functionObjects::regionVelocity::execute()
{
    const sphCloudObject& obj = cloud();
    if (!obj.gather())
    {
        return true;
    }
    const sphParticles& c = obj.cloud();
    const clusterAnalysis& ca = obj.clusters();
    const List<sphCluster>& clusters = ca.clusters();
    const labelList& clusterOf = ca.clusterOf();
    const collisionParameters& par = obj.parameters();
    const scalar t = time_.value();
    const scalar width =
        contactWidth_ > 0 ? contactWidth_ : 2*obj.drops().dx();

    // Largest distance of each cluster's particles from its centre
    scalarField rMax(clusters.size(), Zero);
    forAll(c.x, i)
    {
        const label k = clusterOf[i];
        rMax[k] = max(rMax[k], mag(c.x[i] - clusters[k].centre));
    }

    speedStats contact, interior, edge;
    forAll(c.x, i)
    {
        const label k = clusterOf[i];
        const scalar s = mag(c.U[i]);
        const scalar r = mag(c.x[i] - clusters[k].centre);
        const bool inContact = mag(par.planeDistance(c.x[i], t)) < width;
        if (inContact)
        {
            contact.add(s);
        }
        else if (r < interiorFraction_*clusters[k].semiAxes.x())
        {
            interior.add(s);
        }
        if (r > edgeFraction_*rMax[k])
        {
            edge.add(s);
        }
    }

    file()
        << t << tab
        << contact.mean() << tab << contact.max << tab << contact.n << tab
        << interior.mean() << tab << interior.max << tab << interior.n << tab
        << edge.mean() << tab << edge.max << tab << edge.n << endl;

    return true;
}
