#include "laplacePressure.H"
#include "dropPressure.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(laplacePressure, 0);
    addToRunTimeSelectionTable(functionObject, laplacePressure, dictionary);
}
}


Foam::functionObjects::laplacePressure::laplacePressure
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject(name, runTime, dict, "laplacePressure", {"pFar"}),
    pFar_(dict.getOrDefault<scalar>("pFar", 0))
{
    writeColumns
    (
        "Time pCentre1 R1 sigma1 sigmaEq21_1 pCentre2 R2 sigma2 sigmaEq21_2 "
        "We WeEq21   (sigma: Young-Laplace 2 sigma/R; Eq21: sigma/R)"
    );
}


bool Foam::functionObjects::laplacePressure::execute()
{
    const sphCloudObject& obj = cloud();
    if (!obj.gather())
    {
        return true;
    }
    const sphSystem& sph = obj.system();
    const clusterAnalysis& ca = obj.clusters();
    const List<sphCluster>& clusters = ca.clusters();
    const scalarField p(obj.pressure());

    OFstream& os = file();
    os  << time_.value();

    scalar sigma1 = 0, sigmaEq21_1 = 0;
    for (label k = 0; k < 2; ++k)
    {
        if (k < clusters.size())
        {
            const scalar dp = dropPressure::centrePressure
            (
                obj.cloud(), p, sph.kernel(), ca.clusterOf(), k,
                clusters[k].centre
            ) - pFar_;
            const scalar R =
                dropPressure::clusterRadius(obj.cloud(), ca.clusterOf(), k);
            const scalar sigma = dp*R/2;
            const scalar sigmaEq21 = dp*R;
            if (k == 0)
            {
                sigma1 = sigma;
                sigmaEq21_1 = sigmaEq21;
            }
            os  << tab << dp + pFar_ << tab << R << tab << sigma << tab
                << sigmaEq21;
        }
        else
        {
            os  << tab << 0 << tab << 0 << tab << 0 << tab << 0;
        }
    }

    const collisionParameters& par = obj.parameters();
    const scalar rho0 = sph.eos().rho0();
    os  << tab << par.weber(rho0, max(sigma1, 0))
        << tab << par.weber(rho0, max(sigmaEq21_1, 0)) << endl;

    return true;
}
