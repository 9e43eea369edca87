/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::particleShifting

Description
    Particle shifting (Lind et al. 2012, J. Comput. Phys. 231): at each
    step every particle is moved down the gradient of the particle
    concentration C = sum_j V_j W_ij,

        dx_i = - A h^2 grad C_i,

    except at the free surface (|grad C| h > freeSurfaceThreshold), where
    grad C is the surface normal and a shift would move the surface.
    It keeps the arrangement isotropic: without it a drop cut from the
    cubic lattice remembers that lattice as an elastic rest state, and the
    disordered surface lets the csf surface force feed capillary modes
    (validation/oscillatingDrop). With fieldCorrection (the default) the
    velocity, density and internal energy move with the particle to first
    order, f_i += dx_i . grad f_i (Lind et al.), grad f from the positions
    before the shift (a particle that carries its velocity unchanged
    diffuses the velocity field; on oscillatingDrop the correction changes
    the damping by about 1%, so the damping's growth with A has another
    cause). Neither form conserves momentum and energy exactly.

    The shift is summed in the rate loop (Foam::shiftingTerm) and applied
    after it: grad C is the cache's, that of the last rate evaluation (one
    drift behind; where the surface force keeps no colour, the term sums
    one), grad f and the rates are those of the positions before the shift,
    and the neighbour list is that of the same positions.

    The shift of a step is A h^2 |grad C|, about 0.05 A h for a disordered
    interior.

    \verbatim
        particleShifting
        {
            coefficient          0.05;   // A
            freeSurfaceThreshold 0.1;    // optional, |grad C| h
            fieldCorrection      true;   // optional
        }
    \endverbatim

    Without the sub-dictionary there is no shifting.

SourceFiles
    particleShifting.C

\*---------------------------------------------------------------------------*/

#ifndef particleShifting_H
#define particleShifting_H

#include "dictionary.H"
#include "sphParticles.H"
#include "cellLinkedList.H"
#include "sphKernel.H"
#include "shiftingTerm.H"

namespace Foam
{

class particleShifting
{
    //- A (0: off)
    scalar coefficient_;

    //- |grad C| h above which a particle is at the free surface
    scalar threshold_;

    //- Carry U, rho and e to the shifted position (Taylor, first order)
    bool fieldCorrection_;

    //- The term of the last rate evaluation
    mutable shiftingTerm term_;

public:

    //- From the optional particleShifting sub-dictionary of sphDict
    explicit particleShifting(const dictionary& sphDict);

    bool active() const
    {
        return coefficient_ > 0;
    }

    //- Prepare the term for the cloud sorted by the neighbour list: the
    //  colour gradient from the cache, which the surface force keeps or
    //  else the term (a colour pass where the cache is empty)
    const shiftingTerm& term
    (
        const sphParticles& cloud,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        const bool modelKeepsColour
    ) const;

    //- Pair loops of term() (a colour pass where the cache is empty)
    label nLoops(const sphParticles& cloud) const
    {
        return cloud.colourCached() ? 0 : 1;
    }

    //- Move the particles by the shifts of the last term, and correct U, e
    //  and (correctDensity) rho
    void apply(sphParticles& cloud, const bool correctDensity) const;
};

} // End namespace Foam

#endif
