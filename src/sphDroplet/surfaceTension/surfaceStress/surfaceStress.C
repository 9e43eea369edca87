#include "surfaceStress.H"
#include "areaEnergy.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "symmTensorField.H"

namespace Foam
{
namespace surfaceTensions
{
    defineTypeNameAndDebug(surfaceStress, 0);
    addToRunTimeSelectionTable(surfaceTension, surfaceStress, dictionary);
}
}


Foam::surfaceTensions::surfaceStress::surfaceStress(const dictionary& dict)
:
    surfaceTension(dict),
    hourglass_(dict.getOrDefault<scalar>("hourglassCoefficient", 4.5)),
    factor_(0)
{
    sphTools::checkKeywords(dict, {"model", "sigma", "hourglassCoefficient"});
    sigma_ = readSigma(dict);
    if (!(hourglass_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'hourglassCoefficient' in " << dict.name()
            << " must be >= 0, but is " << hourglass_ << nl
            << exit(FatalIOError);
    }
}


void Foam::surfaceTensions::surfaceStress::calibrate
(
    const scalar dx,
    const sphKernel& kernel
) const
{
    // The area of areaEnergy with a vanishing Huber threshold: |g| itself
    factor_ = 1/areaEnergy::latticeArea(kernel, dx, SMALL/kernel.h());
    Info<< "surfaceStress: stress factor f = " << factor_ << " from the"
        << " cubic lattice of dx = " << dx << " m" << endl;
}


Foam::vectorField Foam::surfaceTensions::surfaceStress::colourGradient
(
    const sphParticles& cloud,
    const scalarField& V,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
) const
{
    vectorField g(cloud.size(), Zero);
    neighbours.forEachNeighbour
    (
        cloud.x, kernel.rSupport2(),
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            const scalar r = std::sqrt(r2);
            g[i] += (V[j]*kernel.dWdr(r)/r)*rij;
        }
    );
    return g;
}


void Foam::surfaceTensions::surfaceStress::addAcceleration
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    vectorField& dUdt
) const
{
    prepare(cloud, rho, kernel);
    const scalarField V(cloud.mass/rho);
    const vectorField g(colourGradient(cloud, V, neighbours, kernel));

    // Stress and unit normal; below gMin (round-off of a filled support)
    // a particle is interior and carries neither
    const scalar gMin = 1e-6/kernel.h();
    const scalar sf = sigma_*factor_;
    symmTensorField S(g.size(), Zero);
    vectorField n(g.size(), Zero);
    forAll(g, i)
    {
        const scalar mg = mag(g[i]);
        if (mg > gMin)
        {
            n[i] = g[i]/mg;
            S[i] = sf*mg*(symmTensor::I - sqr(n[i]));
        }
    }

    const scalar C = 0.5*hourglass_*sigma_;
    neighbours.forEachNeighbour
    (
        cloud.x, kernel.rSupport2(),
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            const scalar r = std::sqrt(r2);
            const scalar dW = kernel.dWdr(r);
            const vector gradW = (dW/r)*rij;
            vector F = (S[i] + S[j]) & gradW;
            const vector gb = 0.5*(g[i] + g[j]);
            const scalar mgb = mag(gb);
            const scalar ge = gb & rij;
            if (C > 0 && mgb > gMin && mag(ge) > VSMALL)
            {
                const vector tg =
                    2*gb - n[i]*(n[i] & gb) - n[j]*(n[j] & gb);
                F -= (C*sign(ge)*dW/(mgb*r))*tg;
            }
            dUdt[i] += (V[i]*V[j]/cloud.mass[i])*F;
        }
    );
}


Foam::scalar Foam::surfaceTensions::surfaceStress::surfaceEnergy
(
    const sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
) const
{
    if (!calibrated(kernel))
    {
        return 0;
    }
    const scalarField V(cloud.mass/cloud.rho);
    return sigma_*factor_*sum(V*mag(colourGradient(cloud, V, neighbours, kernel)));
}
