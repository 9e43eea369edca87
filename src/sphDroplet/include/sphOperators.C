#include "sphOperators.H"

Foam::vectorField Foam::sphTools::colourGradient
(
    const vectorField& x,
    const scalarField& V,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
)
{
    vectorField g(x.size(), Zero);
    neighbours.forEachNeighbour
    (
        x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            scalar W, F;
            kernel.WF(r2, W, F);
            g[i] += V[j]*F*rij;
        }
    );
    return g;
}


Foam::scalarField Foam::sphTools::colour
(
    const vectorField& x,
    const scalarField& V,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
)
{
    scalarField c(V*kernel.Wtab(0));
    neighbours.forEachNeighbour
    (
        x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector&, const scalar r2)
        {
            c[i] += V[j]*kernel.Wtab(r2);
        }
    );
    return c;
}
