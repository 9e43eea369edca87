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


Foam::tmp<Foam::scalarField> Foam::sphTools::normalDivergence
(
    const vectorField& x,
    const scalarField& V,
    const boolList& valid,
    const vectorField& nHat,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
)
{
    const label n = x.size();
    const scalar W0 = kernel.Wtab(0);
    scalarField divN(n, Zero), wSum(n, Zero);
    forAll(wSum, i)
    {
        wSum[i] = valid[i] ? V[i]*W0 : 0;
    }
    neighbours.forEachNeighbour
    (
        x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            if (!valid[i] || !valid[j]) return;
            scalar W, F;
            kernel.WF(r2, W, F);
            divN[i] += V[j]*F*((nHat[j] - nHat[i]) & rij);
            wSum[i] += V[j]*W;
        }
    );

    tmp<scalarField> tkappa(new scalarField(n, Zero));
    scalarField& kappa = tkappa.ref();
    forAll(kappa, i)
    {
        if (valid[i] && wSum[i] > 0)
        {
            kappa[i] = divN[i]/wSum[i];
        }
    }
    return tkappa;
}
