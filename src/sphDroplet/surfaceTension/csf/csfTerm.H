/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::csfTerm

Description
    The curvature stage of Foam::surfaceTensions::csf as a term of a gather
    loop, so that it is summed in the rate loop with the kernel value and
    gradient that loop evaluates anyway, instead of a neighbour pass of its
    own. prepare() takes the colour c and the normal n = -grad c of the
    cloud's cache (sphParticles::colour, gradColour); per pair the term
    adds, between particles with a valid normal,

        divN_i += V_j F_ij (nHat_j - nHat_i).r_ij,   wSum_i += V_j W_ij,

    and at the end of particle i it adds - f sigma kappa_i n_i/rho_i to
    dUdt_i with kappa_i = divN_i/wSum_i (carried to the surface with
    depthCorrection).

    With current normals, prepare() first runs the colour pass at the
    present positions, and the result is that of the separate passes bit
    for bit. With lagged normals the loop also sums the colour and its
    gradient of each particle (the same sums, in the same order, as the
    colour pass) into the cache, and the next evaluation takes its normals
    from there: the surface force lags the positions by one step, and the
    colour pass is run only where the cache is empty (the first step).

    A term of the fused rate loop (Foam::sphPairTerm).
SourceFiles
    csfTerm.C

\*---------------------------------------------------------------------------*/

#ifndef csfTerm_H
#define csfTerm_H

#include "sphParticles.H"
#include "cellLinkedList.H"
#include "sphKernel.H"
#include "sphPairTerm.H"
#include "alignedAllocator.H"
#include "colourPacks.H"

namespace Foam
{

class csfTerm
:
    public sphPairTermOf<csfTerm>
{
    //- What the term needs of particle j: its unit normal and volume, the
    //  volume negative (and the normal 0) without a valid normal
    struct alignas(32) normalData
    {
        scalar nx, ny, nz, V;
    };

    alignedVector<normalData> nd_;

    //- The colour and its gradient that the force uses; with lagged
    //  normals the loop writes the present ones over them, particle by
    //  particle after its force
    scalar* c_;
    vector* gradC_;

    const sphKernel* kernel_;
    scalar W0_;
    scalar fSigma_;
    bool depthCorrection_;
    bool lagged_;

public:

    //- Particle i's normal, and its sums in packs (a lane sums every 8th
    //  neighbour)
    struct accumulator
    {
        scalar nx, ny, nz;
        bool valid;
        scalarPack divN, wSum;
        colourPacks colour;
    };

    csfTerm();

    //- The normals of the cloud with densities rho and their validity
    //  (|n| > nMin), for the factor f sigma: from the colour pass, or with
    //  lagged normals from the cloud's cache where it holds a colour
    void prepare
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        const scalar nMin,
        const scalar fSigma,
        const bool depthCorrection,
        const bool lagged
    );

    accumulator begin(const label i) const
    {
        const normalData& d = nd_[i];
        const bool valid = d.V > 0;
        const scalarPack zero = {};
        return accumulator
        {
            d.nx, d.ny, d.nz, valid, zero, firstLane(valid ? d.V*W0_ : 0),
            colourPacks::start(std::abs(d.V)*W0_)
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
        scalarPack d[4] = {};
        neighbourRecords(nd_.data(), p, d);
        const scalarPack zero = {};
        if (lagged_)
        {
            a.colour.add(p, select(d[3] < 0, -d[3], d[3]), W, F);
        }
        if (a.valid)
        {
            // Without a branch on j: an invalid neighbour adds zeros
            const scalarPack V = select(d[3] < 0, zero, d[3]);
            a.divN += V*F
               *(
                    (d[0] - a.nx)*p.rx
                  + (d[1] - a.ny)*p.ry
                  + (d[2] - a.nz)*p.rz
                );
            a.wSum += V*W;
        }
    }

    void end
    (
        const label i,
        const accumulator& a,
        const scalar rho,
        vector& dUdt
    ) const
    {
        const scalar wSum = sumLanes(a.wSum);
        if (a.valid && wSum > 0)
        {
            scalar kappa = sumLanes(a.divN)/wSum;
            if (depthCorrection_)
            {
                kappa = surfaceCurvature(kappa, c_[i], *kernel_);
            }
            dUdt += fSigma_*kappa/rho*gradC_[i];
        }
        if (lagged_)
        {
            c_[i] = a.colour.colour();
            gradC_[i] = a.colour.gradient();
        }
    }

    //- The curvature kappa at the depth of colour c carried out to the
    //  surface (depthCorrection): parallel surfaces of a sphere, the factor
    //  kept above 1/2 so that concave necks are not over-corrected
    static scalar surfaceCurvature
    (
        const scalar kappa,
        const scalar c,
        const sphKernel& kernel
    )
    {
        return kappa/max(1 + 0.5*kappa*kernel.halfSpaceDepth(c), 0.5);
    }

    //- The term alone: its gather over the neighbours, adding to dUdt
    void addAcceleration
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        vectorField& dUdt
    ) const;
};

} // End namespace Foam

#endif
