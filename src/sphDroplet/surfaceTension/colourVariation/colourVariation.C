#include "colourVariation.H"
#include "areaEnergy.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace surfaceTensions
{
    defineTypeNameAndDebug(colourVariation, 0);
    addToRunTimeSelectionTable(surfaceTension, colourVariation, dictionary);
}
}


Foam::surfaceTensions::colourVariation::colourVariation
(
    const dictionary& dict
)
:
    surfaceTension(dict),
    gridSpacing_
    (
        sphTools::getInRangeOrDefault
        (
            dict, "gridSpacing", 0.5, 0, false, 2, true
        )
    ),
    threshold_
    (
        sphTools::getInRangeOrDefault
        (
            dict, "threshold", 0.01, 0, false, 1, true
        )
    ),
    deadZone_
    (
        sphTools::getInRangeOrDefault
        (
            dict, "deadZone", 0, 0, true, 1, false
        )
    ),
    levelA_(0),
    levelB_(0),
    factor_(0),
    delta_(0),
    delta0_(0),
    gridD_(0),
    tableScale_(0)
{
    sphTools::checkKeywords
    (
        dict, {"model", "sigma", "gridSpacing", "threshold", "deadZone", "kernel",
            "hByDx", "levels"}
    );
    if (dict.found("levels"))
    {
        const scalarList ab(dict.get<scalarList>("levels"));
        if
        (
            ab.size() != 2
         || !(ab[0] > 0.5 && ab[0] < ab[1] && ab[1] < 1)
        )
        {
            FatalIOErrorInFunction(dict)
                << "levels " << ab << " in " << dict.name()
                << ": give (a b) with 1/2 < a < b < 1" << exit(FatalIOError);
        }
        levelA_ = ab[0];
        levelB_ = ab[1];
    }
    if (dict.found("kernel") || dict.found("hByDx"))
    {
        kernelDict_.add("kernel", dict.get<word>("kernel"));
        kernelDict_.add("hByDx", dict.get<scalar>("hByDx"));
        kernelDict_.name() = dict.name();
    }
    sigma_ = readSigma(dict);
}




template<class Op>
void Foam::surfaceTensions::colourVariation::forNodes
(
    const state& s,
    const vector& x,
    const scalar rS,
    const Op& op
) const
{
    const scalar D = gridD_;
    const vector d = (x - s.origin)/D;
    const scalar rD = rS/D;
    const label i0 = max(label(0), label(std::ceil(d.x() - rD)));
    const label i1 = min(s.nx - 1, label(std::floor(d.x() + rD)));
    const label j0 = max(label(0), label(std::ceil(d.y() - rD)));
    const label j1 = min(s.ny - 1, label(std::floor(d.y() + rD)));
    const label k0 = max(label(0), label(std::ceil(d.z() - rD)));
    const label k1 = min(s.nz - 1, label(std::floor(d.z() + rD)));
    const scalar rS2 = sqr(rS);
    for (label i = i0; i <= i1; ++i)
    {
        for (label j = j0; j <= j1; ++j)
        {
            for (label k = k0; k <= k1; ++k)
            {
                const vector r(s.origin + D*vector(i, j, k) - x);
                if (magSqr(r) < rS2) op(s.index(i, j, k), r);
            }
        }
    }
}


Foam::surfaceTensions::colourVariation::state
Foam::surfaceTensions::colourVariation::evaluate
(
    const sphParticles& cloud,
    const scalarField& rho,
    const sphKernel& solverKernel
) const
{
    const sphKernel& kernel = colourKernel(solverKernel);
    const scalar D = gridD_;
    const scalar rS = kernel.rSupport();
    state s;
    s.V = cloud.mass/rho;

    const vector xBar = sum(cloud.mass*cloud.x)/sum(cloud.mass);
    const vector lo = min(cloud.x) - xBar - vector::one*rS;
    const vector hi = max(cloud.x) - xBar + vector::one*rS;
    const vector n0
    (
        std::floor(lo.x()/D) - 1, std::floor(lo.y()/D) - 1,
        std::floor(lo.z()/D) - 1
    );
    s.origin = xBar + D*(n0 + 0.5*vector::one);
    s.nx = label(std::ceil(hi.x()/D) - n0.x()) + 2;
    s.ny = label(std::ceil(hi.y()/D) - n0.y()) + 2;
    s.nz = label(std::ceil(hi.z()/D) - n0.z()) + 2;
    const scalar nNodes = scalar(s.nx)*s.ny*s.nz;
    if (nNodes > 2e8)
    {
        FatalErrorInFunction
            << "colourVariation: the grid over the cloud would have "
            << nNodes << " nodes (spacing " << D << " m); the cloud spreads"
            << " too far for it" << exit(FatalError);
    }

    // Scattered by slabs along x, two supports thick: the slabs of one
    // parity write to disjoint nodes, so they run in parallel, and each
    // node sums its particles in an order that does not depend on threads
    const label w = label(std::ceil(2*rS/D)) + 1;
    const label nSlabs = s.nx/w + 1;
    labelList slabStart(nSlabs + 1, Zero), order(cloud.size());
    labelList slab(cloud.size());
    forAll(cloud.x, j)
    {
        slab[j] = min(label((cloud.x[j].x() - s.origin.x())/D)/w, nSlabs - 1);
        ++slabStart[slab[j] + 1];
    }
    for (label b = 0; b < nSlabs; ++b)
    {
        slabStart[b + 1] += slabStart[b];
    }
    {
        labelList fill(SubList<label>(slabStart, nSlabs));
        forAll(cloud.x, j)
        {
            order[fill[slab[j]]++] = j;
        }
    }
    const bool levels = levelB_ > 0;
    vectorField g(label(nNodes), Zero);
    scalarField c(levels ? label(nNodes) : 0, Zero);
    for (label parity = 0; parity < 2; ++parity)
    {
        #pragma omp parallel for schedule(dynamic)
        for (label b = parity; b < nSlabs; b += 2)
        {
            for (label o = slabStart[b]; o < slabStart[b + 1]; ++o)
            {
                const label j = order[o];
                const scalar Vj = s.V[j];
                forNodes
                (
                    s, cloud.x[j], rS,
                    [&](const label n, const vector& r)
                    {
                        scalar W, F, dF;
                        if (levels)
                        {
                            tableWFG(magSqr(r), W, F, dF);
                            c[n] += Vj*W;
                        }
                        else
                        {
                            tableFG(magSqr(r), F, dF);
                        }
                        g[n] += (Vj*F)*r;
                    }
                );
            }
        }
    }
    s.psi.setSize(g.size());
    s.q.setSize(g.size());
    s.s2.setSize(c.size());
    #pragma omp parallel for schedule(static)
    for (label n = 0; n < g.size(); ++n)
    {
        if (levels)
        {
            scalar S1, S2;
            window(c[n], S1, S2);
            const vector u(qOf(S1*g[n]));
            s.psi[n] = psiOf(S1*mag(g[n]));
            s.q[n] = S1*u;
            s.s2[n] = S2*(u & g[n]);
        }
        else
        {
            s.psi[n] = psiOf(mag(g[n]));
            s.q[n] = qOf(g[n]);
        }
    }
    return s;
}


void Foam::surfaceTensions::colourVariation::gradients
(
    const sphParticles& cloud,
    const scalarField& rho,
    const sphKernel& kernel,
    vectorField& Dx,
    scalarField& P
) const
{
    prepare(cloud, rho, kernel);
    const state s(evaluate(cloud, rho, kernel));
    const scalar sf = sigma_*factor_*pow3(gridD_);
    const sphKernel& cK = colourKernel(kernel);
    const scalar rS = cK.rSupport();
    const label N = cloud.size();
    Dx.setSize(N);
    P.setSize(N);
    const bool levels = s.s2.size();
    #pragma omp parallel for schedule(static)
    for (label j = 0; j < N; ++j)
    {
        vector hq(Zero);
        scalar gq = 0;
        forNodes
        (
            s, cloud.x[j], rS,
            [&](const label n, const vector& r)
            {
                scalar W, F, dF;
                if (levels)
                {
                    tableWFG(magSqr(r), W, F, dF);
                    hq += (s.s2[n]*F)*r;
                    gq += s.s2[n]*W;
                }
                else
                {
                    tableFG(magSqr(r), F, dF);
                }
                const vector& q = s.q[n];
                const scalar rq = r & q;
                hq += F*q + (2*dF*rq)*r;
                gq += F*rq;
            }
        );
        Dx[j] = -sf*s.V[j]*hq;
        P[j] = -sf*gq;
    }
}


void Foam::surfaceTensions::colourVariation::addAcceleration
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    vectorField& dUdt
) const
{
    // D_j = dE/dx_j on the fixed grid, and P_j = - dE/dV_j
    vectorField Dx;
    scalarField P;
    gradients(cloud, rho, kernel, Dx, P);
    const scalarField V(cloud.mass/rho);

    // The grid follows the centre of mass: a uniform part that makes the
    // forces sum to zero
    const vector aBar = sum(Dx)/sum(cloud.mass);
    const scalarField& m = cloud.mass;
    forAll(dUdt, j)
    {
        dUdt[j] += aBar - Dx[j]/m[j];
    }

    // P through the pressure gradient of the continuity form (or with the
    // summation density the number-density form), as in areaEnergy
    const bool nd = numberDensity_;
    neighbours.forEachNeighbour
    (
        cloud.x, kernel.rSupport2(),
        [&](const label k, const label j, const vector& rkj, const scalar r2)
        {
            scalar Wt, Ft;
            kernel.WF(r2, Wt, Ft);
            const scalar cP = surfacePressureCoefficient
            (
                nd, V[k], V[j], P[k], P[j], m[k], m[j], rho[k], rho[j]
            );
            dUdt[k] -= (cP*Ft)*rkj;
        }
    );
}


void Foam::surfaceTensions::colourVariation::addPressure
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList&,
    const sphKernel& kernel,
    scalarField& p
) const
{
    vectorField Dx;
    scalarField P;
    gradients(cloud, rho, kernel, Dx, P);
    p += P;
}


Foam::scalar Foam::surfaceTensions::colourVariation::surfaceEnergy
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
    const state s(evaluate(cloud, cloud.rho, kernel));
    return sigma_*factor_*pow3(gridD_)*sum(s.psi);
}
