#include "kineticEnergySplit.H"
#include "cellLinkedList.H"
#include "sphKernel.H"


Foam::kineticEnergySplit Foam::kineticEnergySplit::of
(
    const vectorField& x,
    const vectorField& U,
    const scalarField& mass,
    const scalarField& rho,
    const sphKernel& kernel
)
{
    kineticEnergySplit k;
    const label n = x.size();
    if (n == 0)
    {
        return k;
    }

    // Sorted copies for the cell-linked list
    cellLinkedList cll(kernel.rSupport());
    labelList newToOld;
    cll.build(x, newToOld);
    vectorField xs(n), us(n);
    scalarField Vs(n);
    forAll(newToOld, s)
    {
        const label i = newToOld[s];
        xs[s] = x[i];
        us[s] = U[i];
        Vs[s] = mass[i]/rho[i];
    }

    const scalar W0 = kernel.Wtab(0);
    vectorField sumVuW(n);
    scalarField sumVW(n);
    forAll(xs, i)
    {
        sumVuW[i] = Vs[i]*W0*us[i];
        sumVW[i] = Vs[i]*W0;
    }
    cll.forEachNeighbour
    (
        xs,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector&, const scalar r2)
        {
            const scalar VW = Vs[j]*kernel.Wtab(r2);
            sumVuW[i] += VW*us[j];
            sumVW[i] += VW;
        }
    );

    forAll(xs, s)
    {
        const scalar m = mass[newToOld[s]];
        const vector ubar = sumVuW[s]/sumVW[s];
        k.total += 0.5*m*magSqr(us[s]);
        k.resolved += 0.5*m*magSqr(ubar);
        k.fluctuation += 0.5*m*magSqr(us[s] - ubar);
    }
    return k;
}
