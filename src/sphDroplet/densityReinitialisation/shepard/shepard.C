#include "shepard.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityReinitialisations
{
    defineTypeNameAndDebug(shepard, 0);
    addToRunTimeSelectionTable(densityReinitialisation, shepard, dictionary);
}
}


Foam::densityReinitialisations::shepard::shepard(const dictionary& dict)
:
    densityReinitialisation(dict)
{}


void Foam::densityReinitialisations::shepard::correct
(
    const sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& rhoNew
) const
{
    const scalar W0 = kernel.Wtab(0);
    rhoNew = cloud.mass*W0;
    scalarField norm(cloud.mass/cloud.rho*W0);

    neighbours.forEachNeighbour
    (
        cloud.x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector&, const scalar r2)
        {
            const scalar W = kernel.Wtab(r2);
            rhoNew[i] += cloud.mass[j]*W;
            norm[i] += cloud.mass[j]/cloud.rho[j]*W;
        }
    );

    rhoNew /= norm;
}
