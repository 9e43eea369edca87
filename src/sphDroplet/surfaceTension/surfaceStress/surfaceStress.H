/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::surfaceTensions::surfaceStress

Description
    Continuum surface stress (Lafaurie et al. 1994) in the SPH form of
    Zhang & Hu's SPHinXsys, for a free surface in vacuum: the surface
    tension is the divergence of a tangential stress, with no curvature,

        g_i = sum_j V_j grad_i W_ij,          V = m/rho (colour gradient)
        S_i = sigma f (|g_i| I - g_i g_i/|g_i|)         (stress [N/m^2])
        F_i = V_i sum_j V_j (S_i + S_j + H_ij) . grad_i W_ij,

    f from the cubic lattice of the set-up spacing (E/A = sigma on its half
    space, as areaEnergy). The stress part is a symmetric flux: linear
    momentum is conserved to round-off. H_ij is SPHinXsys' penalty on the
    zero-energy modes of the stress (the particle-scale arrangements that
    it does not see),

        H_ij . grad_i W_ij = - C sigma/2 sign(gb.e) W'(r)/(|gb| r) (T_i + T_j) gb,
        gb = (g_i + g_j)/2,  T = I - n n,  e = r_ij/r,

    with C = hourglassCoefficient (4.5 in SPHinXsys; 0 switches it off);
    it changes sign with e, so it too is antisymmetric in the pair and
    momentum stays conserved. The stress has no discrete energy:
    the surface energy reported is sigma f sum_i V_i |g_i|, the area that
    areaEnergy conserves, so energy.dat shows how far the scheme is from
    conserving it. A candidate for the energy-consistent surface force:
    measured in the validation README.

    \verbatim
        surfaceTension
        {
            model       surfaceStress;
            sigma       0.0728;     // [N/m]
            hourglassCoefficient 4.5;   // optional
        }
    \endverbatim

SourceFiles
    surfaceStress.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceTensions_surfaceStress_H
#define surfaceTensions_surfaceStress_H

#include "surfaceTension.H"

namespace Foam
{
namespace surfaceTensions
{

class surfaceStress
:
    public surfaceTension
{
    //- C of the zero-energy-mode penalty
    scalar hourglass_;

    //- Calibration, on the first call
    mutable scalar factor_;

    virtual void calibrate(const scalar dx, const sphKernel& kernel) const;

    //- Colour gradient of every particle, for volumes V
    vectorField colourGradient
    (
        const sphParticles& cloud,
        const scalarField& V,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;


public:

    TypeName("surfaceStress");

    explicit surfaceStress(const dictionary& dict);

    scalar factor() const
    {
        return factor_;
    }

    virtual label nLoops() const
    {
        return 2;
    }

    virtual void addAcceleration
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        vectorField& dUdt
    ) const;

    virtual scalar surfaceEnergy
    (
        const sphParticles& cloud,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;
};

} // End namespace surfaceTensions
} // End namespace Foam

#endif
