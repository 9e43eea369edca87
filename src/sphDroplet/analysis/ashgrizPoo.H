/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Namespace
    Foam::ashgrizPoo

Description
    The regime boundaries of binary water-drop collisions of Ashgriz & Poo
    (1990, J. Fluid Mech. 221; doc/validation.md, section 2), in their
    conventions: We = rho V^2 d_s/sigma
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

    The functions are inline, here: a few lines each.

\*---------------------------------------------------------------------------*/

#ifndef ashgrizPoo_H
#define ashgrizPoo_H

#include "collisionRegime.H"

namespace Foam
{
namespace ashgrizPoo
{

//- We above which reflexive separation occurs (VGREAT: none)
inline scalar reflexiveWeber(const scalar B, const scalar sizeRatio = 1);

//- We above which stretching separation occurs (VGREAT: none)
inline scalar stretchingWeber(const scalar B, const scalar sizeRatio = 1);

//- The regime the boundaries predict for a water collision
inline collisionRegime::regime expectedRegime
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


// * * * * * * * * * * * * * * * * Definitions * * * * * * * * * * * * * * //

inline Foam::scalar Foam::ashgrizPoo::reflexiveWeber
(
    const scalar B,
    const scalar sizeRatio
)
{
    const scalar D = sizeRatio;
    const scalar xi = 0.5*B*(1 + D);
    if (xi >= 1)
    {
        return VGREAT;
    }
    const scalar eta1 = 2*sqr(1 - xi)*Foam::sqrt(1 - sqr(xi)) - 1;
    const scalar eta2 =
        2*sqr(D - xi)*Foam::sqrt(max(sqr(D) - sqr(xi), 0)) - pow3(D);
    const scalar den = pow6(D)*eta1 + eta2;
    if (den <= 0)
    {
        return VGREAT;
    }
    return
        3*(7*Foam::pow(1 + pow3(D), 2.0/3.0) - 4*(1 + sqr(D)))*D
       *sqr(1 + pow3(D))/den;
}


inline Foam::scalar Foam::ashgrizPoo::stretchingWeber
(
    const scalar B,
    const scalar sizeRatio
)
{
    const scalar D = sizeRatio;
    const scalar tau = (1 - B)*(1 + D);
    const scalar phiS =
        tau > 1
      ? 1 - sqr(2 - tau)*(1 + tau)/4
      : sqr(tau)*(3 - tau)/4;
    const scalar phiL =
        tau > D
      ? 1 - sqr(2*D - tau)*(D + tau)/(4*pow3(D))
      : sqr(tau)*(3*D - tau)/(4*pow3(D));
    const scalar den =
        sqr(D)*((1 + pow3(D)) - (1 - sqr(B))*(phiS + pow3(D)*phiL));
    if (den <= 0)
    {
        return VGREAT;
    }
    return
        4*sqr(1 + pow3(D))
       *Foam::sqrt(3*(1 + D)*(1 - B)*(pow3(D)*phiS + phiL))/den;
}


inline Foam::collisionRegime::regime Foam::ashgrizPoo::expectedRegime
(
    const scalar We,
    const scalar B,
    const scalar sizeRatio
)
{
    if (B > 0 && We > stretchingWeber(B, sizeRatio))
    {
        return collisionRegime::regime::stretchingSeparation;
    }
    if (We > reflexiveWeber(B, sizeRatio))
    {
        return collisionRegime::regime::reflexiveSeparation;
    }
    return collisionRegime::regime::coalescence;
}


#endif
