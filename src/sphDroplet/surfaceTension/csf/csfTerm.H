/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::csfTerm

Description
    The curvature stage of Foam::surfaceTensions::csf as a term of a gather
    loop, so that it is summed in the rate loop with the kernel value and
    gradient that loop evaluates anyway, instead of a neighbour pass of its
    own. prepare() takes the colour pass (c, n = -grad c, nHat); per pair
    the term adds, between particles with a valid normal,

        divN_i += V_j F_ij (nHat_j - nHat_i).r_ij,   wSum_i += V_j W_ij,

    and at the end of particle i it adds - f sigma kappa_i n_i/rho_i to
    dUdt_i with kappa_i = divN_i/wSum_i (carried to the surface with
    depthCorrection). The sums are those of the separate pass in the same
    order, so the result is the same bit for bit.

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
#include <vector>

namespace Foam
{

class csfTerm
:
    public sphPairTermOf<csfTerm>
{
    //- What the term needs of particle j: its unit normal and volume (0
    //  without a valid normal)
    struct alignas(32) normalData
    {
        scalar nx, ny, nz, V;
    };

    std::vector<normalData> nd_;

    //- Colour and (outward) normal of each particle
    scalarField c_;
    vectorField nrm_;

    const sphKernel* kernel_;
    scalar W0_;
    scalar fSigma_;
    bool depthCorrection_;

public:

    struct accumulator
    {
        scalar nx, ny, nz;
        bool valid;
        scalar divN, wSum;
    };

    csfTerm();

    //- The colour pass of the cloud with densities rho: normals and their
    //  validity (|n| > nMin), for the factor f sigma
    void prepare
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        const scalar nMin,
        const scalar fSigma,
        const bool depthCorrection
    );

    accumulator begin(const label i) const
    {
        const normalData& d = nd_[i];
        const bool valid = d.V > 0;
        return accumulator{d.nx, d.ny, d.nz, valid, 0, valid ? d.V*W0_ : 0};
    }

    inline void add
    (
        accumulator& a,
        const label j,
        const scalar W,
        const scalar F,
        const vector& rij
    ) const
    {
        if (!a.valid) return;
        const normalData& d = nd_[j];
        if (d.V > 0)
        {
            a.divN += d.V*F
               *(
                    (d.nx - a.nx)*rij.x()
                  + (d.ny - a.ny)*rij.y()
                  + (d.nz - a.nz)*rij.z()
                );
            a.wSum += d.V*W;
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
        if (a.valid && a.wSum > 0)
        {
            scalar kappa = a.divN/a.wSum;
            if (depthCorrection_)
            {
                kappa = surfaceCurvature(kappa, c_[i], *kernel_);
            }
            dUdt -= fSigma_*kappa/rho*nrm_[i];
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
