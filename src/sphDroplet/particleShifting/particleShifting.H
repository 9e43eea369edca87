/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::particleShifting

Description
    Particle shifting (Lind et al. 2012, J. Comput. Phys. 231): after each
    drift every particle is moved down the gradient of the particle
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

    Where the surface force keeps the colour gradient of the last rate
    evaluation (csf's lagged normals) the shift takes that one, one drift
    behind, instead of a colour pass of its own.

    The shift of a step is A h^2 |grad C|, about 0.05 A h for a disordered
    interior; the neighbour list of the step is kept (pairs that move into
    the support's last 2% are missed; W is 1e-4 of W(0) there).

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

public:

    //- From the optional particleShifting sub-dictionary of sphDict
    explicit particleShifting(const dictionary& sphDict);

    bool active() const
    {
        return coefficient_ > 0;
    }

    //- Pair loops of a shift, with the colour gradient given or not
    label nLoops(const bool givenGradC) const
    {
        return (fieldCorrection_ ? 1 : 0) + (givenGradC ? 0 : 1);
    }

    //- Shift the particles of the cloud, sorted by the neighbour list,
    //  down grad C: gradC if given (the last rate evaluation's, one drift
    //  behind), else that of the present positions
    void shift
    (
        sphParticles& cloud,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        const vectorField* gradC = nullptr
    ) const;
};

} // End namespace Foam

#endif
