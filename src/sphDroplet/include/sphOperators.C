#include "sphOperators.H"
#include "colourPacks.H"

namespace
{

//- The colour and its gradient of particle i, summed in registers
//  (colourPacks, as the rate loop's terms sum them)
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
        Foam::colourPacks s;

        SPH_INLINE void addPack(const Foam::pairPack& p)
        {
            const Foam::scalarPack zero = {};
            Foam::scalarPack W, F;
            kernel.WF(p, W, F);
            Foam::scalarPack Vj = zero;
            for (int l = 0; l < Foam::packWidth; ++l)
            {
                Vj[l] = V[p.j[l]];
            }
            s.add(p, Vj, W, F);
        }
    };

    accumulator begin(const Foam::label i) const
    {
        return accumulator{V, kernel, Foam::colourPacks::start(V[i]*W0)};
    }

    void end(const Foam::label i, const accumulator& a) const
    {
        c[i] = a.s.colour();
        gradC[i] = a.s.gradient();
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
    neighbours.gatherPacks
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
