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
    gridD_(0)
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
    s.D = D;
    s.nx = label(std::ceil(hi.x()/D) - n0.x()) + 2;
    s.ny = label(std::ceil(hi.y()/D) - n0.y()) + 2;
    s.nz = label(std::ceil(hi.z()/D) - n0.z()) + 2;
    s.nzPad = s.nz + packWidth;
    s.shape = shape_;
    s.rS = rS;
    const scalar nNodes = scalar(s.nx)*s.ny*s.nzPad;
    if (nNodes > 2e8)
    {
        FatalErrorInFunction
            << "colourVariation: the grid over the cloud would have "
            << nNodes << " nodes (spacing " << D << " m); the cloud spreads"
            << " too far for it" << exit(FatalError);
    }

    // Each thread writes the rows of x of its own blocks, from the
    // particles within a support of them, in the order of their x bins:
    // each node sums its particles in an order that no thread count changes
    const label nx = s.nx;
    labelList binStart(nx + 1, Zero), order(cloud.size()), bin(cloud.size());
    forAll(cloud.x, j)
    {
        bin[j] = min(label((cloud.x[j].x() - s.origin.x())/D), nx - 1);
        ++binStart[bin[j] + 1];
    }
    for (label i = 0; i < nx; ++i)
    {
        binStart[i + 1] += binStart[i];
    }
    {
        labelList fill(SubList<label>(binStart, nx));
        forAll(cloud.x, j)
        {
            order[fill[bin[j]]++] = j;
        }
    }
    const bool levels = levelB_ > 0;
    const label N = label(nNodes);
    scalarField gx(N, Zero), gy(N, Zero), gz(N, Zero);
    scalarField c(levels ? N : 0, Zero);
    const colourGradient G
    {
        gx.data(), gy.data(), gz.data(), levels ? c.data() : nullptr
    };
    const label reach = label(std::ceil(rS/D)) + 1, rows = 4;
    #pragma omp parallel for schedule(dynamic)
    for (label ia = 0; ia < nx; ia += rows)
    {
        const label ib = min(ia + rows, nx) - 1;
        const label o0 = binStart[max(ia - reach, label(0))];
        const label o1 = binStart[min(ib + reach, nx - 1) + 1];
        scatterColour
        (
            s, cloud.x, s.V, order.cdata() + o0, o1 - o0, ia, ib, G
        );
    }
    s.psi.setSize(N);
    s.qx.setSize(N);
    s.qy.setSize(N);
    s.qz.setSize(N);
    s.s2.setSize(c.size());
    #pragma omp parallel for schedule(static)
    for (label n = 0; n < N; ++n)
    {
        const vector g(gx[n], gy[n], gz[n]);
        vector u;
        if (levels)
        {
            scalar S1, S2;
            window(c[n], S1, S2);
            u = qOf(S1*g);
            s.psi[n] = psiOf(S1*mag(g));
            s.s2[n] = S2*(u & g);
            u *= S1;
        }
        else
        {
            s.psi[n] = psiOf(mag(g));
            u = qOf(g);
        }
        s.qx[n] = u.x();
        s.qy[n] = u.y();
        s.qz[n] = u.z();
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
    const label N = cloud.size();
    Dx.setSize(N);
    P.setSize(N);
    const colourWeights q
    {
        s.qx.cdata(), s.qy.cdata(), s.qz.cdata(),
        s.s2.size() ? s.s2.cdata() : nullptr
    };
    #pragma omp parallel for schedule(static)
    for (label j = 0; j < N; ++j)
    {
        vector hq;
        scalar gq;
        gatherColour(s, cloud.x[j], q, hq, gq);
        Dx[j] = -sf*s.V[j]*hq;
        P[j] = -sf*gq;
    }
}


const Foam::sphPairTerm* Foam::surfaceTensions::colourVariation::pairTerm
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList&,
    const sphKernel& kernel
) const
{
    // D_j = dE/dx_j on the fixed grid, and P_j = - dE/dV_j
    vectorField Dx;
    gradients(cloud, rho, kernel, Dx, termP_);
    termV_ = cloud.mass/rho;

    // The grid follows the centre of mass: a uniform part that makes the
    // forces sum to zero
    const vector aBar = sum(Dx)/sum(cloud.mass);
    termA_ = aBar - Dx/cloud.mass;

    // P through the pressure gradient of the continuity form (or with the
    // summation density the number-density form), as in areaEnergy
    term_.numberDensity = numberDensity_;
    term_.V = termV_.cdata();
    term_.P = termP_.cdata();
    term_.m = cloud.mass.cdata();
    term_.rho = rho.cdata();
    term_.a = termA_.cdata();
    return &term_;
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
