#include "sphOperators.H"

void Foam::sphTools::colourAndGradient
(
    const vectorField& x,
    const scalarField& V,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& c,
    vectorField& gradC
)
{
    c = V*kernel.Wtab(0);
    gradC.setSize(x.size());
    gradC = Zero;
    neighbours.forEachNeighbour
    (
        x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            scalar W, F;
            kernel.WF(r2, W, F);
            c[i] += V[j]*W;
            gradC[i] += V[j]*F*rij;
        }
    );
}


Foam::vectorField Foam::sphTools::colourGradient
(
    const vectorField& x,
    const scalarField& V,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
)
{
    scalarField c;
    vectorField g;
    colourAndGradient(x, V, neighbours, kernel, c, g);
    return g;
}
