#include "csf.H"
#include "sphDictionaryCheck.H"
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
    scalarField c, kappa;
    vectorField nrm;
    curvature(cloud, rho, neighbours, kernel, c, nrm, kappa);

    forAll(dUdt, i)
    {
        if (validNormal(nrm[i], kernel))
        {
            const scalar k =
                depthCorrection_
              ? surfaceCurvature(kappa[i], c[i], kernel)
              : kappa[i];
            dUdt[i] -= freeSurfaceFactor_*sigma_*k/rho[i]*nrm[i];
        }
    }
}
