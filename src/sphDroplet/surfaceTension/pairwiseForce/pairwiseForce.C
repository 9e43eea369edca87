#include "pairwiseForce.H"
#include "sphDictionaryCheck.H"
#include "mathematicalConstants.H"
#include "pairLattice.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace surfaceTensions
{
    defineTypeNameAndDebug(pairwiseForce, 0);
    addToRunTimeSelectionTable(surfaceTension, pairwiseForce, dictionary);
}
}

using Foam::constant::mathematical::pi;


template<class F>
Foam::scalarField Foam::surfaceTensions::pairwiseForce::pairSum
(
    const sphParticles& cloud,
    const cellLinkedList& neighbours,
    const F& f
) const
{
    scalarField sums(cloud.size(), Zero);
    neighbours.forEachNeighbour
    (
        cloud.x,
        sqr(range_),
        [&](const label i, const label, const vector&, const scalar r2)
        {
            sums[i] += f(std::sqrt(r2));
        }
    );
    return sums;
}


Foam::surfaceTensions::pairwiseForce::pairwiseForce(const dictionary& dict)
:
    surfaceTension(dict),
    rangeByH_(dict.getOrDefault<scalar>("rangeByH", 2)),
    range_(0),
    strength_(0),
    bulkEnergy_(0),
    bulkVirial_(0),
    term_()
{
    sphTools::checkKeywords(dict, {"model", "sigma", "rangeByH"});
    sigma_ = readSigma(dict);
    if (rangeByH_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rangeByH' in " << dict.name()
            << " must be positive, but is " << rangeByH_ << nl
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::surfaceTensions::pairwiseForce::force1
(
    const scalar r,
    const scalar R
)
{
    return r < R ? profile(r*r, R) : 0;
}


Foam::scalar Foam::surfaceTensions::pairwiseForce::potential1
(
    const scalar r,
    const scalar R
)
{
    return r < R ? -(2*R/(3*pi))*(1 + std::sin(1.5*pi*r/R)) : 0;
}


void Foam::surfaceTensions::pairwiseForce::latticeSums
(
    const scalar R,
    const scalar dx,
    scalar& sigma1,
    scalar& e1,
    scalar& virial1
)
{
    const label nMax = label(std::ceil(R/dx)) + 1;
    sigma1 = 0;
    e1 = 0;
    virial1 = 0;
    for (label a = -nMax; a <= nMax; ++a)
    {
        for (label b = -nMax; b <= nMax; ++b)
        {
            for (label c = -nMax; c <= nMax; ++c)
            {
                if (a == 0 && b == 0 && c == 0) continue;
                const scalar r = dx*std::sqrt(scalar(a*a + b*b + c*c));
                const scalar u = potential1(r, R);
                e1 += 0.5*u;
                virial1 += r*force1(r, R)/(6*pow3(dx));
                // Pairs across the plane between x = 0 and x = dx: a column
                // holds a such pairs at separation a > 0
                if (a > 0)
                {
                    sigma1 -= a*u/(2*sqr(dx));
                }
            }
        }
    }
}


void Foam::surfaceTensions::pairwiseForce::calibrate
(
    const scalar dx,
    const sphKernel& kernel
) const
{
    range_ = min(rangeByH_*kernel.h(), kernel.rSupport());
    scalar sigma1, e1, virial1;
    latticeSums(range_, dx, sigma1, e1, virial1);
    if (sigma1 <= 0)
    {
        FatalErrorInFunction
            << "pairwiseForce: range " << range_ << " m holds no attractive"
            << " lattice pair at spacing " << dx << " m" << exit(FatalError);
    }
    strength_ = sigma_/sigma1;
    bulkEnergy_ = strength_*e1;
    bulkVirial_ = strength_*virial1;
    Info<< "pairwiseForce: range " << range_ << " m (" << range_/dx
        << " dx), strength s = " << strength_ << " N from sigma = "
        << sigma_ << " N/m on the cubic lattice of dx = " << dx << " m;"
        << " bulk virial pressure " << bulkVirial_ << " Pa, offset "
        << -bulkVirial_ << " Pa" << endl;

    // A capillary flow has to shear the cold pair structure (validation
    // README, the pairwise force's elasticity)
    scalar C44, Cprime;
    latticeModuli(range_, dx, strength_, -bulkVirial_, kernel, C44, Cprime);
    const scalar G = max(mag(C44), mag(Cprime))*dx/sigma_;
    Info<< "pairwiseForce: shear moduli of that lattice C44 = " << C44
        << " Pa, (C11 - C12)/2 = " << Cprime << " Pa (negative: the lattice"
        << " gives way to that shear); the larger is " << G << " sigma/dx,"
        << " so a drop of R/dx above " << 1/max(G, VSMALL) << " meets a"
        << " shear stiffness above its capillary pressure sigma/R" << endl;
}


void Foam::surfaceTensions::pairwiseForce::latticeModuli
(
    const scalar R,
    const scalar dx,
    const scalar s,
    const scalar pOffset,
    const sphKernel& kernel,
    scalar& C44,
    scalar& Cprime
)
{
    const label nMax = label(std::ceil(max(R, kernel.rSupport())/dx)) + 1;
    const scalar c = 2*pOffset*pow3(pow3(dx));
    pairLattice::shearModuli
    (
        dx,
        nMax,
        [&](const scalar r){ return s*potential1(r, R) + c*kernel.W(r); },
        C44,
        Cprime
    );
}


const Foam::sphPairTerm* Foam::surfaceTensions::pairwiseForce::pairTerm
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList&,
    const sphKernel& kernel
) const
{
    prepare(cloud, rho, kernel);
    term_.R = range_;
    term_.s = strength_;
    term_.mass = cloud.mass.cdata();
    return &term_;
}


Foam::scalar Foam::surfaceTensions::pairwiseForce::surfaceEnergy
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
    const scalar R = range_;
    const scalarField u
    (
        pairSum(cloud, neighbours, [R](scalar r){ return potential1(r, R); })
    );
    return 0.5*strength_*sum(u) - cloud.size()*bulkEnergy_;
}


void Foam::surfaceTensions::pairwiseForce::addPressure
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& p
) const
{
    prepare(cloud, rho, kernel);
    const scalar R = range_;
    const scalarField w
    (
        pairSum(cloud, neighbours, [R](scalar r){ return r*force1(r, R); })
    );
    const label n = p.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        p[i] += strength_*rho[i]/(6*cloud.mass[i])*w[i];
    }
}
