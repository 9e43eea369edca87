#include "csf.H"
#include "sphOperators.H"

void Foam::surfaceTensions::csf::curvature
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& c,
    vectorField& n,
    scalarField& kappa
) const
{
    const scalarField V(cloud.mass/rho);

    // Outward normals: minus the gradient of the colour c = sum_j V_j W_ij
    sphTools::colourAndGradient(cloud.x, V, neighbours, kernel, c, n);
    n = -n;

    boolList valid(n.size());
    vectorField nHat(n.size(), Zero);
    forAll(n, i)
    {
        valid[i] = validNormal(n[i], kernel);
        if (valid[i])
        {
            nHat[i] = n[i]/mag(n[i]);
        }
    }

    // div(nHat), renormalised over the valid neighbours
    kappa = sphTools::normalDivergence
    (
        cloud.x, V, valid, nHat, neighbours, kernel
    );
}
