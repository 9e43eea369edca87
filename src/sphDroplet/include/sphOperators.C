#include "sphOperators.H"

namespace
{

//- The colour and its gradient of particle i, summed in registers
struct colourGather
{
    const Foam::scalar* __restrict__ V;
    const Foam::sphKernel& kernel;
    const Foam::scalar W0;
    Foam::scalarField& c;
    Foam::vectorField& gradC;

    struct accumulator
    {
        const Foam::scalar* __restrict__ V;
        const Foam::sphKernel& kernel;
        Foam::scalar c, gx, gy, gz;

        inline void add
        (
            const Foam::label j,
            const Foam::vector& rij,
            const Foam::scalar r2
        )
        {
            Foam::scalar W, F;
            kernel.WF(r2, W, F);
            c += V[j]*W;
            const Foam::scalar s = V[j]*F;
            gx += s*rij.x();
            gy += s*rij.y();
            gz += s*rij.z();
        }
    };

    accumulator begin(const Foam::label i) const
    {
        return accumulator{V, kernel, V[i]*W0, 0, 0, 0};
    }

    void end(const Foam::label i, const accumulator& a) const
    {
        c[i] = a.c;
        gradC[i] = Foam::vector(a.gx, a.gy, a.gz);
    }
};

} // End anonymous namespace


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
    c.setSize(x.size());
    gradC.setSize(x.size());
    neighbours.gather
    (
        x,
        kernel.rSupport2(),
        colourGather{V.cdata(), kernel, kernel.Wtab(0), c, gradC}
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
