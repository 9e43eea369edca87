/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::collisionParameters

Description
    The parameters of a binary collision from the first two drops of
    constant/dropletProperties (Ashgriz & Poo 1990 conventions):
      - d_s, d_l: the smaller and larger (volume-equivalent) diameters,
        size ratio Delta = d_s/d_l;
      - V_r: the relative velocity;
      - B = 2X/(d_s + d_l), X the offset of the centres perpendicular to the
        relative velocity;
      - the initial contact plane: normal along the line of centres, through
        the point that divides it in the ratio of the radii, moving with the
        centre-of-mass velocity;
      - We = rho V_r^2 d_s/sigma, Re = rho V_r d_s/mu,
        Oh = mu/sqrt(rho sigma d_s).

    The inverse, from the description of a collision to the drops that
    realise it, is layout(): collisionCase writes its cases with it, so a
    case and the solver's reading of it share one set of formulas.

\*---------------------------------------------------------------------------*/

#ifndef collisionParameters_H
#define collisionParameters_H

#include "dropletSet.H"
#include "FixedList.H"

namespace Foam
{

struct collisionParameters
{
    scalar dSmall = 0, dLarge = 0;
    scalar sizeRatio = 1;
    scalar relativeVelocity = 0;
    scalar impactParameter = 0;

    //- Gap between the surfaces along x at t = 0, in smaller diameters
    scalar gap = 0;

    //- Direction of the relative velocity (the collision axis)
    vector axis = vector(1, 0, 0);

    //- Contact plane at t = 0, its normal and velocity
    point planePoint = Zero;
    vector planeNormal = vector(1, 0, 0);
    vector planeVelocity = Zero;

    //- Mass of each drop at t = 0 (from its volume and rho0)
    scalarField dropMass;

    //- From the first two drops of a set
    collisionParameters(const dropletSet& drops, const scalar rho0);

    //- From a description: the larger diameter, the size ratio, the
    //  relative velocity, the impact parameter and the initial gap between
    //  the surfaces in smaller diameters (drops along x, see layout)
    collisionParameters
    (
        const scalar dLarge,
        const scalar sizeRatio,
        const scalar relativeVelocity,
        const scalar impactParameter,
        const scalar gap,
        const scalar rho0
    );

    //- Relative velocity of a Weber number, rho V^2 d_small/sigma
    static scalar weberVelocity
    (
        const scalar We,
        const scalar rho,
        const scalar sigma,
        const scalar dSmall
    );

    //- Centres and velocities of the larger (0) and the smaller drop (1):
    //  the relative velocity along x, the surfaces gap*d_small apart along
    //  x, the centres offset along y by B (d_s + d_l)/2, and the centre of
    //  mass at rest at the origin
    void layout
    (
        FixedList<point, 2>& centres,
        FixedList<vector, 2>& velocities
    ) const;

    //- Signed distance of x from the contact plane at time t (> 0 on the
    //  side of drop 1)
    scalar planeDistance(const point& x, const scalar t) const
    {
        return (x - planePoint - t*planeVelocity) & planeNormal;
    }

    scalar weber(const scalar rho, const scalar sigma) const
    {
        return sigma > 0 ? rho*sqr(relativeVelocity)*dSmall/sigma : GREAT;
    }

    scalar reynolds(const scalar rho, const scalar mu) const
    {
        return mu > 0 ? rho*relativeVelocity*dSmall/mu : GREAT;
    }

    scalar ohnesorge(const scalar rho, const scalar mu, const scalar sigma)
    const
    {
        return sigma > 0 ? mu/Foam::sqrt(rho*sigma*dSmall) : GREAT;
    }
};

} // End namespace Foam

#endif
