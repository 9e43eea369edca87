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
    depthCorrection_(dict.getOrDefault<bool>("depthCorrection", false)),
    laggedNormals_(dict.getOrDefault<bool>("laggedNormals", true))
{
    sphTools::checkKeywords
    (
        dict,
        {
            "model", "sigma", "threshold", "freeSurfaceFactor",
            "depthCorrection", "laggedNormals"
        }
    );
    sigma_ = readSigma(dict);
}


const Foam::sphPairTerm* Foam::surfaceTensions::csf::pairTerm
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
) const
{
    term_.prepare
    (
        cloud,
        rho,
        neighbours,
        kernel,
        threshold_/kernel.h(),
        freeSurfaceFactor_*sigma_,
        depthCorrection_,
        laggedNormals_
    );
    return &term_;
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
    // The colour pass, then the curvature pass on its own
    pairTerm(cloud, rho, neighbours, kernel);
    term_.addAcceleration(cloud, rho, neighbours, dUdt);
}
