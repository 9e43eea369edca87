/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Namespace
    Foam::ashgrizPoo

Description
    The regime boundaries of binary water-drop collisions of Ashgriz & Poo
    (1990, J. Fluid Mech. 221), in their conventions: We = rho V^2 d_s/sigma
    (V the relative velocity, d_s the smaller diameter), size ratio
    Delta = d_s/d_l and impact parameter B = 2X/(d_s + d_l).

    Reflexive separation occurs above
    \verbatim
        We_R = 3 [7 (1 + D^3)^(2/3) - 4 (1 + D^2)] D (1 + D^3)^2
              /(D^6 eta1 + eta2)
        eta1 = 2 (1 - xi)^2 sqrt(1 - xi^2) - 1
        eta2 = 2 (D - xi)^2 sqrt(D^2 - xi^2) - D^3,   xi = B (1 + D)/2
    \endverbatim
    (D = Delta), the energy balance of the reflexive motion against the
    surface energy of the merged drop; stretching separation above
    \verbatim
        We_S = 4 (1 + D^3)^2 sqrt(3 (1 + D)(1 - B)(D^3 phi_s + phi_l))
              /(D^2 [(1 + D^3) - (1 - B^2)(phi_s + D^3 phi_l)])
        tau = (1 - B)(1 + D)
        phi_s = 1 - (2 - tau)^2 (1 + tau)/4    if tau > 1
                tau^2 (3 - tau)/4              otherwise
        phi_l = 1 - (2D - tau)^2 (D + tau)/(4 D^3)   if tau > D
                tau^2 (3D - tau)/(4 D^3)             otherwise
    \endverbatim
    where phi_s, phi_l are the volume fractions of each drop in the
    overlap region, whose stretching energy is set against the surface
    energy of the interaction region.

    Where a formula has no positive value (We_R for large B, We_S at B = 0)
    the boundary does not exist: the functions return VGREAT. Water at one
    atmosphere does not bounce, so the expected regime is one of
    coalescence, reflexiveSeparation and stretchingSeparation (stretching
    wins where both are exceeded, as in the paper's regime map).

SourceFiles
    ashgrizPoo.C

\*---------------------------------------------------------------------------*/

#ifndef ashgrizPoo_H
#define ashgrizPoo_H

#include "collisionRegime.H"

namespace Foam
{
namespace ashgrizPoo
{

//- We above which reflexive separation occurs (VGREAT: none)
scalar reflexiveWeber(const scalar B, const scalar sizeRatio = 1);

//- We above which stretching separation occurs (VGREAT: none)
scalar stretchingWeber(const scalar B, const scalar sizeRatio = 1);

//- The regime the boundaries predict for a water collision
collisionRegime::regime expectedRegime
(
    const scalar We,
    const scalar B,
    const scalar sizeRatio = 1
);

//- Its name (collisionRegime::names)
inline word expectedRegimeName
(
    const scalar We,
    const scalar B,
    const scalar sizeRatio = 1
)
{
    return collisionRegime::names[expectedRegime(We, B, sizeRatio)];
}

} // End namespace ashgrizPoo
} // End namespace Foam

#endif
