/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::colourPacks

Description
    The colour c_i = sum_j V_j W_ij of a particle and its gradient
    sum_j V_j F_ij x_ij, summed in packs of neighbours (scalarPack.H): the
    one form of these sums for every loop that takes them (the colour pass,
    csf's lagged normals, the particle shifting), so that they agree bit for
    bit.

\*---------------------------------------------------------------------------*/

#ifndef colourPacks_H
#define colourPacks_H

#include "scalarPack.H"
#include "vector.H"

namespace Foam
{

struct colourPacks
{
    scalarPack c, gx, gy, gz;

    //- The sums of a particle, starting from its own V_i W(0)
    static SPH_INLINE colourPacks start(const scalar VW0)
    {
        const scalarPack zero = {};
        return colourPacks{firstLane(VW0), zero, zero, zero};
    }

    //- The neighbours of a pack with volumes V
    SPH_INLINE void add
    (
        const pairPack& p,
        const scalarPack V,
        const scalarPack W,
        const scalarPack F
    )
    {
        c += V*W;
        const scalarPack VF = V*F;
        gx += VF*p.rx;
        gy += VF*p.ry;
        gz += VF*p.rz;
    }

    scalar colour() const
    {
        return sumLanes(c);
    }

    vector gradient() const
    {
        return vector(sumLanes(gx), sumLanes(gy), sumLanes(gz));
    }
};

} // End namespace Foam

#endif
