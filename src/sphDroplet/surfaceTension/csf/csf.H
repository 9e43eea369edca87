/*---------------------------------------------------------------------------*\
Class
    Foam::surfaceTensions::csf

Description
    Continuum surface force for a free surface (Brackbill et al. 1992, in
    the SPH form of Morris 2000), with the liquid's colour c = 1 and the
    vacuum's c = 0:

        n_i   = - sum_j V_j grad_i W_ij             (outward; |n| ~ delta)
        kappa = div(n/|n|), renormalised by the kernel sum of the neighbours
                with a valid normal (|n| > threshold/h), Morris (2000)
        a_i   = - f sigma kappa_i n_i / rho_i

    Across the particles of a free surface the colour falls from 1 to about
    1/2 only (the vacuum half of the smoothed interface holds no particles),
    so n integrates to 1/2; f = 2 (freeSurfaceFactor) restores the Laplace
    jump sigma kappa. Measured on staticDrop (validation). It is not a pair
    force: momentum is conserved to the accuracy of the normals, not to
    round-off.

    The colour pass is a neighbour loop of its own; the curvature and the
    force are summed in the solver's rate loop (csfTerm), which evaluates
    the kernel of each pair once for all its terms. With laggedNormals the
    rate loop also sums the colour, and the force of a step takes the
    normals of the step before: one neighbour pass less per step, at a
    first-order lag of the normals (validation/README.md).

    kappa is the curvature of the colour's level set through the particle,
    which lies a depth d inside the surface: 2/(R - d) on a sphere, a bias
    of about dx/R. With depthCorrection the curvature is carried out to the
    surface, kappa_s = kappa/(1 + kappa d/2) (parallel surfaces of a sphere),
    d from the particle's colour c_i = sum_j V_j W_ij as the depth at which
    a filled half space has that colour (sphKernel::halfSpaceDepth). The
    factor 1 + kappa d/2 is kept above 1/2, so concave necks are not
    over-corrected. With particle shifting it gives the Laplace pressure
    within 0.5% at R/dx 10 and the Rayleigh period within 3% at R/dx 8-10
    (validation/README.md); off by default, so the collision tutorials keep
    the outcomes they were measured with.

    \verbatim
        surfaceTension
        {
            model       csf;
            sigma       0.0728;     // [N/m]
            threshold   0.1;        // optional: |n| h below which a particle
                                    // is interior
            freeSurfaceFactor 2;    // optional
            depthCorrection false;  // optional: curvature at the surface
            laggedNormals true;     // optional: the last step's normals
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef surfaceTensions_csf_H
#define surfaceTensions_csf_H

#include "surfaceTension.H"
#include "csfTerm.H"

namespace Foam
{
namespace surfaceTensions
{

class csf
:
    public surfaceTension
{
    scalar threshold_;

    //- The colour of a free surface falls from 1 to about 1/2 across the
    //  particles (the vacuum half of the smoothed interface holds none), so
    //  |n| integrates to 1/2 across them: the force is scaled by 2
    scalar freeSurfaceFactor_;

    //- Carry the curvature from the particle's depth out to the surface
    bool depthCorrection_;

    //- Normals of the last step, summed in its rate loop, instead of a
    //  colour pass of their own
    bool laggedNormals_;

    //- The curvature stage, summed in the rate loop
    mutable csfTerm term_;

public:

    TypeName("csf");

    explicit csf(const dictionary& dict);

    virtual label nLoops() const
    {
        return 2;
    }

    //- The colour pass; the curvature pass is the term's
    virtual const sphPairTerm* pairTerm
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;

    //- Lagged normals sum it in the loop, current ones in prepare
    virtual bool refreshesColourCache() const
    {
        return true;
    }

    virtual label nTermLoops() const
    {
        return laggedNormals_ ? 0 : 1;
    }

    virtual void addAcceleration
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        vectorField& dUdt
    ) const;

    //- The colour c, the outward normal n and the curvature kappa at the
    //  particle's depth (0 where n is not valid) that the force uses
    //  (csfCurvature.C; written by sphModelFields)
    void curvature
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        scalarField& c,
        vectorField& n,
        scalarField& kappa
    ) const;

    //- Is n the normal of a surface particle (|n| > threshold/h)?
    bool validNormal(const vector& n, const sphKernel& kernel) const
    {
        return mag(n) > threshold_/kernel.h();
    }

    //- The curvature kappa at the depth of colour c carried out to the
    //  surface (depthCorrection)
    static scalar surfaceCurvature
    (
        const scalar kappa,
        const scalar c,
        const sphKernel& kernel
    )
    {
        return csfTerm::surfaceCurvature(kappa, c, kernel);
    }
};

} // End namespace surfaceTensions
} // End namespace Foam

#endif
