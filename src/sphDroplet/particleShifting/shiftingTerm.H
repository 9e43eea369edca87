/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::shiftingTerm

Description
    Foam::particleShifting as a term of the rate loop, so that its sums take
    the loop's kernel evaluation of each pair instead of passes of their own.
    The shift of particle i, dx_i = - A h^2 grad C_i (none at the free
    surface), takes the colour gradient of the cloud's cache, that of the
    last rate evaluation (one drift behind); per pair the term sums the field
    correction

        dU_i, drho_i, de_i = sum_j V_j (f_j - f_i) F_ij dx_i . r_ij

    of the velocity, density and internal energy at the loop's positions,
    and, where the surface force keeps no colour of its own, the colour and
    its gradient into the cache for the next shift. apply() then moves the
    particles and corrects their fields: the rates of the step are those of
    the positions before the shift, as the neighbour list is.

    A term of the fused rate loop, run beside the surface force's term
    (Foam::sphPairTerm, pairTermPair).

SourceFiles
    particleShifting.C

\*---------------------------------------------------------------------------*/

#ifndef shiftingTerm_H
#define shiftingTerm_H

#include "sphParticles.H"
#include "sphKernel.H"
#include "scalarPack.H"
#include "alignedAllocator.H"
#include "colourPacks.H"

namespace Foam
{

class particleShifting;

class shiftingTerm
{
    //- What the term needs of particle j, in one cache line
    struct alignas(64) fieldData
    {
        scalar ux, uy, uz, rho, e, V;
    };

    alignedVector<fieldData> fd_;

    //- The colour cache of the cloud (read for the shift of i before the
    //  term overwrites it, where it sums its own)
    scalar* c_;
    vector* gradC_;

    //- The shift and the field corrections of each particle, written by
    //  the (const) loop
    mutable vectorField dx_;
    mutable vectorField dU_;
    mutable scalarField dRho_;
    mutable scalarField dE_;

    scalar a_;           // A h^2
    scalar gradCMax2_;   // |grad C|^2 above which a particle is at the surface
    scalar W0_;
    bool correct_;
    bool ownColour_;

    friend class particleShifting;

public:

    struct accumulator
    {
        const fieldData& fi;
        scalar dxx, dxy, dxz;
        scalarPack ux, uy, uz, rho, e;
        colourPacks colour;
    };

    shiftingTerm();

    accumulator begin(const label i) const
    {
        const vector& g = gradC_[i];
        const bool shift = magSqr(g) <= gradCMax2_;
        const scalarPack zero = {};
        const fieldData& fi = fd_[i];
        return accumulator
        {
            fi,
            shift ? -a_*g.x() : 0, shift ? -a_*g.y() : 0, shift ? -a_*g.z() : 0,
            zero, zero, zero, zero, zero,
            colourPacks::start(fi.V*W0_)
        };
    }

    SPH_INLINE void addPack
    (
        accumulator& a,
        const pairPack& p,
        const scalarPack W,
        const scalarPack F
    ) const
    {
        scalarPack fj[8];
        neighbourRecords(fd_.data(), p, fj);
        if (correct_)
        {
            const scalarPack s =
                fj[5]*F*(a.dxx*p.rx + a.dxy*p.ry + a.dxz*p.rz);
            a.ux += s*(fj[0] - a.fi.ux);
            a.uy += s*(fj[1] - a.fi.uy);
            a.uz += s*(fj[2] - a.fi.uz);
            a.rho += s*(fj[3] - a.fi.rho);
            a.e += s*(fj[4] - a.fi.e);
        }
        if (ownColour_)
        {
            a.colour.add(p, fj[5], W, F);
        }
    }

    void end(const label i, const accumulator& a, const scalar, vector&) const
    {
        dx_[i] = vector(a.dxx, a.dxy, a.dxz);
        if (correct_)
        {
            dU_[i] = vector(sumLanes(a.ux), sumLanes(a.uy), sumLanes(a.uz));
            dRho_[i] = sumLanes(a.rho);
            dE_[i] = sumLanes(a.e);
        }
        if (ownColour_)
        {
            c_[i] = a.colour.colour();
            gradC_[i] = a.colour.gradient();
        }
    }
};

} // End namespace Foam

#endif
