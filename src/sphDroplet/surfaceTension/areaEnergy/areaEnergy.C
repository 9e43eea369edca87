#include "areaEnergy.H"
#include "sphDictionaryCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace surfaceTensions
{
    defineTypeNameAndDebug(areaEnergy, 0);
    addToRunTimeSelectionTable(surfaceTension, areaEnergy, dictionary);
}
}


Foam::surfaceTensions::areaEnergy::areaEnergy(const dictionary& dict)
:
    surfaceTension(dict),
    threshold_
    (
        sphTools::getInRangeOrDefault
        (
            dict, "threshold", 0.1, 0, false, 1, true
        )
    ),
    coreRadius_(dict.getOrDefault<scalar>("coreRadius", 0.6)),
    coreStrength_(dict.getOrDefault<scalar>("coreStrength", 4)),
    factor_(0),
    rCore_(0),
    epsCore_(0)
{
    sphTools::checkKeywords
    (
        dict, {"model", "sigma", "threshold", "coreRadius", "coreStrength"}
    );
    sigma_ = readSigma(dict);
    if (!(coreRadius_ >= 0) || coreRadius_ > 1 || !(coreStrength_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'coreRadius' (in [0, 1]) and 'coreStrength' (>= 0)"
            << " in " << dict.name() << " are " << coreRadius_ << " and "
            << coreStrength_ << nl << exit(FatalIOError);
    }
}


namespace
{

//- Call op(n_x, r) for the lattice sites n != 0 within the support seen by
//  a site of layer a (n_x <= a) of the half-space lattice
template<class Op>
void forLatticeNeighbours
(
    const Foam::label a,
    const Foam::label nMax,
    const Foam::scalar dx,
    const Foam::scalar rS,
    const Op& op
)
{
    using namespace Foam;
    for (label nx = -nMax; nx <= min(a, nMax); ++nx)
    {
        for (label ny = -nMax; ny <= nMax; ++ny)
        {
            for (label nz = -nMax; nz <= nMax; ++nz)
            {
                if (nx == 0 && ny == 0 && nz == 0) continue;
                const scalar r = dx*std::sqrt(scalar(nx*nx + ny*ny + nz*nz));
                if (r < rS) op(nx, r);
            }
        }
    }
}

} // End anonymous namespace


Foam::scalar Foam::surfaceTensions::areaEnergy::latticeArea
(
    const sphKernel& kernel,
    const scalar dx,
    const scalar delta,
    const bool summation
)
{
    // Layer a >= 0 lies at depth a dx and sees the sites n with n_x <= a,
    // of layer a - n_x; the layers deeper than the support have g = 0
    const label nMax = label(std::ceil(kernel.rSupport()/dx));
    const scalar rS = kernel.rSupport();

    // The volumes: dx^3, or the summation density's 1/n of each layer
    scalarList V(2*nMax + 1, pow3(dx));
    if (summation)
    {
        forAll(V, b)
        {
            scalar n = kernel.W(0);
            forLatticeNeighbours
            (
                b, nMax, dx, rS,
                [&](label, scalar r)
                {
                    n += kernel.W(r);
                }
            );
            V[b] = 1/n;
        }
    }

    scalar area = 0;
    for (label a = 0; a <= nMax; ++a)
    {
        // r_ij = x_i - x_j = -n dx: along x only, by symmetry
        scalar g = 0;
        forLatticeNeighbours
        (
            a, nMax, dx, rS,
            [&](label nx, scalar r)
            {
                g += V[a - nx]*kernel.dWdr(r)/r*(-nx*dx);
            }
        );
        area += V[a]*phi(mag(g), delta);
    }
    return area/sqr(dx);
}


void Foam::surfaceTensions::areaEnergy::calibrate
(
    const scalar dx,
    const sphKernel& kernel
) const
{
    factor_ = 1/latticeArea(kernel, dx, threshold_/kernel.h(), numberDensity_);
    rCore_ = coreRadius_*dx;
    epsCore_ = coreStrength_*sigma_*sqr(dx);
    Info<< "areaEnergy: area factor f = " << factor_ << " from the cubic"
        << " lattice of dx = " << dx << " m"
        << (numberDensity_ ? ", with its summation volumes 1/n" : "") << endl;
}


Foam::surfaceTensions::areaEnergy::state
Foam::surfaceTensions::areaEnergy::evaluate
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
) const
{
    const label N = cloud.size();
    const scalar r2S = kernel.rSupport2();
    const scalar delta = threshold_/kernel.h();
    state s;
    s.V = cloud.mass/rho;

    vectorField g(N, Zero);
    neighbours.forEachNeighbour
    (
        cloud.x, r2S,
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            const scalar r = std::sqrt(r2);
            g[i] += (s.V[j]*kernel.dWdr(r)/r)*rij;
        }
    );
    s.phi.setSize(N);
    s.q.setSize(N);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < N; ++i)
    {
        const scalar mg = mag(g[i]);
        s.phi[i] = phi(mg, delta);
        s.q[i] = g[i]/max(mg, delta);
    }
    return s;
}


void Foam::surfaceTensions::areaEnergy::addAcceleration
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    vectorField& dUdt
) const
{
    prepare(cloud, rho, kernel);
    const state s(evaluate(cloud, rho, neighbours, kernel));
    const scalar sf = sigma_*factor_;
    const scalar r2S = kernel.rSupport2();

    // P_k = - dE/dV_k
    scalarField P(-sf*s.phi);
    neighbours.forEachNeighbour
    (
        cloud.x, r2S,
        [&](const label k, const label j, const vector& rkj, const scalar r2)
        {
            const scalar r = std::sqrt(r2);
            P[k] += sf*s.V[j]*kernel.dWdr(r)/r*(s.q[j] & rkj);
        }
    );

    // - dE/dx at fixed V, and P through the pressure gradient of the
    // continuity form with the solver's kernel, so that its work is the
    // change of E through V; with the summation density V = 1/n(x), and
    // the chain rule through n gives the number-density form
    const scalarField& m = cloud.mass;
    const scalar rc = rCore_;
    const bool nd = numberDensity_;
    neighbours.forEachNeighbour
    (
        cloud.x, r2S,
        [&](const label k, const label j, const vector& rkj, const scalar r2)
        {
            const scalar r = std::sqrt(r2);
            const scalar F = kernel.dWdr(r)/r;
            const scalar G = (kernel.d2Wdr2(r) - F)/r2;
            scalar Wt, Ft;
            kernel.WF(r2, Wt, Ft);
            const vector dq = s.q[k] - s.q[j];
            if (r < rc)
            {
                dUdt[k] += (3*epsCore_*sqr(1 - r/rc)/(rc*r*m[k]))*rkj;
            }
            const scalar cP = surfacePressureCoefficient
            (
                nd, s.V[k], s.V[j], P[k], P[j], m[k], m[j], rho[k], rho[j]
            );
            dUdt[k] -=
                (sf*s.V[k]*s.V[j]/m[k])*(F*dq + (G*(rkj & dq))*rkj)
              + (cP*Ft)*rkj;
        }
    );
}


Foam::scalar Foam::surfaceTensions::areaEnergy::surfaceEnergy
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
    const state s(evaluate(cloud, cloud.rho, neighbours, kernel));
    scalarField core(cloud.size(), Zero);
    const scalar rc = rCore_;
    neighbours.forEachNeighbour
    (
        cloud.x, sqr(rc),
        [&](const label i, const label, const vector&, const scalar r2)
        {
            core[i] += 0.5*epsCore_*pow3(1 - std::sqrt(r2)/rc);
        }
    );
    return sigma_*factor_*sum(s.V*s.phi) + sum(core);
}
