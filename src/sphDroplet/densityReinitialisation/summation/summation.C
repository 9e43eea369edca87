#include "summation.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityReinitialisations
{
    defineTypeNameAndDebug(summation, 0);
    addToRunTimeSelectionTable(densityReinitialisation, summation, dictionary);
}
}


Foam::densityReinitialisations::summation::summation(const dictionary& dict)
:
    densityReinitialisation(dict)
{}


void Foam::densityReinitialisations::summation::correct
(
    const sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& rhoNew
) const
{
    const scalar W0 = kernel.Wtab(0);
    rhoNew = cloud.mass*W0;

    neighbours.forEachNeighbour
    (
        cloud.x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector&, const scalar r2)
        {
            rhoNew[i] += cloud.mass[j]*kernel.Wtab(r2);
        }
    );
}
