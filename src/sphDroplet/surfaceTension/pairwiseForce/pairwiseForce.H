/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::surfaceTensions::pairwiseForce

Description
    Inter-particle pairwise force of Tartakovsky & Meakin (2005), repulsive
    at short range and attractive at long range:

        F_ij = s cos(3 pi r_ij/(2 R)) (x_i - x_j)/r_ij,    r_ij <= R,
        m_i du_i/dt += sum_j F_ij,

    with R the range (rangeByH h; default the kernel support 2h). It is a
    central pair force: linear momentum is conserved to round-off, and it
    derives from the pair potential

        u(r) = - s (2R/(3 pi)) (1 + sin(3 pi r/(2 R))),    u(R) = 0,

    so kinetic + internal + sum_pairs u is conserved (the surface energy is
    reported as sum_pairs u minus the bulk value N e_b).

    Calibration from sigma [N/m]: on the simple cubic lattice of spacing dx
    that the drops start from, the work per unit area to split the lattice
    along a lattice plane is 2 sigma,

        sigma = - s/(2 dx^2) sum_{d >= 1} d sum_{ny, nz} u1(dx |(d, ny, nz)|),

    u1 the potential for s = 1, so s = sigma/sigma1. dx is the spacing of
    the set-up (dropletProperties), so a restart calibrates as the start
    did. The same lattice sums
    give the bulk energy per particle e_b = 1/2 sum_{n != 0} u(dx |n|).

    The force adds a virial pressure p_v,i = rho_i/(6 m_i) sum_j r_ij . F_ij
    to the mechanical pressure; addPressure() adds it, so a drop's centre
    pressure is compared with 2 sigma/R as the total of the two. In the bulk
    of the lattice the attraction gives p_v0 = s/(6 dx^3) sum_n r_n F(r_n)
    < 0, which would compress the liquid until the equation of state
    balances it (and the spacing the calibration assumed would be lost);
    the model adds -p_v0 to the equation of state's pressure
    (pressureOffset()), so the bulk stays at rho0.

    Accuracy (validation/README.md): the offset is about 3 sigma/dx, tens of
    times the Laplace pressure, and near the surface the equation of state
    carries it through the SPH pressure gradient, whose own stress there
    changes sigma. On a relaxed drop at R/dx 10 the Laplace pressure is
    34%, 13%, 7.5% low at offset/(rho0 c0^2) = 0.024, 0.006, 0.0015, and 93%
    low at h/dx 2; sphSystem reports the ratio and warns above 0.005.
    The cold pair structure is elastic, with shear moduli of order sigma/dx
    (the log reports the start lattice's, latticeModuli), so a drop's
    capillary flow meets a stiffness R/dx times its sigma/R.

    \verbatim
        surfaceTension
        {
            model       pairwiseForce;
            sigma       0.0728;     // [N/m]
            rangeByH    2;          // optional, R/h (<= the kernel support)
        }
    \endverbatim

SourceFiles
    pairwiseForce.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceTensions_pairwiseForce_H
#define surfaceTensions_pairwiseForce_H

#include "surfaceTension.H"
#include "sphPairTerm.H"
#include "pairCosine.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace surfaceTensions
{

class pairwiseForce
:
    public surfaceTension
{
public:

    //- The force as a term of the rate loop: s F1(r)/r x_ij over the pairs
    //  within the range, summed for particle i and added as force/m_i
    struct term
    :
        public sphPairTermOf<term>
    {
        scalar R, s;
        const scalar* mass;

        struct accumulator
        {
            scalarPack ax, ay, az;
        };

        accumulator begin(const label) const
        {
            const scalarPack zero = {};
            return accumulator{zero, zero, zero};
        }

        //- 8 neighbours at once: the lanes within the range take the force
        SPH_INLINE void addPack
        (
            accumulator& a,
            const pairPack& p,
            const scalarPack,
            const scalarPack
        ) const
        {
            const scalarPack r = sqrtLanes(p.r2);
            const scalarPack zero = {};
            const scalarPack rMin = zero + VSMALL;
            const scalarPack f = select
            (
                p.valid & (r < R),
                s*profile(p.r2, R)/select(r > rMin, r, rMin),
                zero
            );
            a.ax += f*p.rx;
            a.ay += f*p.ry;
            a.az += f*p.rz;
        }

        void end
        (
            const label i,
            const accumulator& a,
            const scalar,
            vector& dUdt
        ) const
        {
            dUdt +=
                vector(sumLanes(a.ax), sumLanes(a.ay), sumLanes(a.az))
               /mass[i];
        }
    };

private:

    //- Range over the smoothing length
    scalar rangeByH_;

    //- Calibration, on the first call (the spacing is known then)
    mutable scalar range_;
    mutable scalar strength_;
    mutable scalar bulkEnergy_;
    mutable scalar bulkVirial_;
    mutable term term_;

    //- Calibrate for spacing dx
    virtual void calibrate(const scalar dx, const sphKernel& kernel) const;

    //- For each particle, the sum of f(r_ij) over its neighbours in range
    template<class F>
    scalarField pairSum
    (
        const sphParticles& cloud,
        const cellLinkedList& neighbours,
        const F& f
    ) const;


public:

    TypeName("pairwiseForce");

    explicit pairwiseForce(const dictionary& dict);

    //- Lattice sums for s = 1: the surface energy per area sigma1, the
    //  bulk energy per particle e1 and the bulk virial pressure virial1,
    //  for range R and spacing dx
    static void latticeSums
    (
        const scalar R,
        const scalar dx,
        scalar& sigma1,
        scalar& e1,
        scalar& virial1
    );

    //- The shear moduli [Pa] (pairLattice.H) of the lattice of spacing dx
    //  that the force of strength s and range R holds together with the
    //  equation of state's offset pOffset; the offset acts through the SPH
    //  pressure gradient as the pair potential 2 pOffset dx^6 W(r)
    static void latticeModuli
    (
        const scalar R,
        const scalar dx,
        const scalar s,
        const scalar pOffset,
        const sphKernel& kernel,
        scalar& C44,
        scalar& Cprime
    );

    //- The force magnitude and the potential for s = 1
    static scalar force1(const scalar r, const scalar R);

    //- cos(3 pi r/(2 R)) from r^2 for a scalar or a pack: the one formula
    //  of the force inside the range, so that the loop and force1 agree bit
    //  for bit
    template<class T>
    static SPH_INLINE T profile(const T r2, const scalar R)
    {
        return pairCosineOfSquare(r2*sqr(1.5*constant::mathematical::pi/R));
    }
    static scalar potential1(const scalar r, const scalar R);

    //- The strength s [N] after calibration
    scalar strength() const
    {
        return strength_;
    }


    virtual scalar pressureOffset() const
    {
        return -bulkVirial_;
    }

    virtual bool serialOnly() const
    {
        return true;
    }

    virtual label nLoops() const
    {
        return 1;
    }

    //- The term of the rate loop (its range is within the kernel support)
    virtual const sphPairTerm* pairTerm
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;

    virtual scalar surfaceEnergy
    (
        const sphParticles& cloud,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;

    virtual void addPressure
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        scalarField& p
    ) const;
};

} // End namespace surfaceTensions
} // End namespace Foam

#endif
