#include "csf.H"
#include "sphDictionaryCheck.H"
#include "sphOperators.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace surfaceTensions
{
    defineTypeNameAndDebug(csf, 0);
    addToRunTimeSelectionTable(surfaceTension, csf, dictionary);
}
}


Foam::surfaceTensions::csf::csf(const dictionary& dict)
:
    surfaceTension(dict),
    threshold_(dict.getOrDefault<scalar>("threshold", 0.1)),
    freeSurfaceFactor_(dict.getOrDefault<scalar>("freeSurfaceFactor", 2)),
    depthCorrection_(dict.getOrDefault<bool>("depthCorrection", false))
{
    sphTools::checkKeywords
    (
        dict,
        {"model", "sigma", "threshold", "freeSurfaceFactor", "depthCorrection"}
    );
    sigma_ = readSigma(dict);
}


void Foam::surfaceTensions::csf::addAcceleration
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    vectorField& dUdt
) const
{
    const label n = cloud.size();
    const scalar r2Max = kernel.rSupport2();
    const scalar nMin = threshold_/kernel.h();
    const scalar W0 = kernel.Wtab(0);

    scalarField V(n);
    forAll(V, i)
    {
        V[i] = cloud.mass[i]/rho[i];
    }

    // Outward normals: minus the gradient of the colour c = sum_j V_j W_ij
    scalarField c;
    vectorField nrm;
    sphTools::colourAndGradient(cloud.x, V, neighbours, kernel, c, nrm);
    nrm = -nrm;

    boolList valid(n);
    vectorField nHat(n, Zero);
    forAll(nrm, i)
    {
        const scalar m = mag(nrm[i]);
        valid[i] = (m > nMin);
        if (valid[i])
        {
            nHat[i] = nrm[i]/m;
        }
    }

    // Curvature div(nHat), renormalised over the valid neighbours
    scalarField divN(n, Zero), wSum(n, Zero);
    forAll(wSum, i)
    {
        wSum[i] = valid[i] ? V[i]*W0 : 0;
    }
    neighbours.forEachNeighbour
    (
        cloud.x,
        r2Max,
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            if (!valid[i] || !valid[j]) return;
            scalar W, F;
            kernel.WF(r2, W, F);
            divN[i] += V[j]*F*((nHat[j] - nHat[i]) & rij);
            wSum[i] += V[j]*W;
        }
    );

    forAll(dUdt, i)
    {
        if (valid[i] && wSum[i] > 0)
        {
            scalar kappa = divN[i]/wSum[i];
            if (depthCorrection_)
            {
                const scalar d = kernel.halfSpaceDepth(c[i]);
                kappa /= max(1 + 0.5*kappa*d, 0.5);
            }
            dUdt[i] -= freeSurfaceFactor_*sigma_*kappa/rho[i]*nrm[i];
        }
    }
}
