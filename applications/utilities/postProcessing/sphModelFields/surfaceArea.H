/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    The factor f of the surface area each particle carries (the field
    surfaceArea), a_i = V_i |grad c_i|/f, with the colour c = sum_j V_j W_ij
    of the case's kernel and V = m/rho, so that a cloud's sum is its area
    from the geometry alone, whatever its surface force. f is the sum of
    V |grad c| per unit area of a lattice ball at the case's spacing with
    the volume of its first drop, as the drops are made (dropletSet): the
    outer particles see only the inner part of the colour's fall, so f
    depends on the kernel and the resolution.

\*---------------------------------------------------------------------------*/

#ifndef sphModelFieldsSurfaceArea_H
#define sphModelFieldsSurfaceArea_H

#include "sphSystem.H"
#include "dropletSet.H"
#include "sphOperators.H"
#include "mathematicalConstants.H"

namespace Foam
{

//- f: sum V |grad c| per unit area of the lattice ball of radius R at
//  spacing dx, filled as dropletSet fills a drop
inline scalar latticeBallAreaFactor
(
    const scalar R,
    const scalar dx,
    const sphKernel& kernel
)
{
    const scalar pi = constant::mathematical::pi;
    const vectorField pts
    (
        dropletSet::latticePoints
        (
            vector::uniform(R), dx, label(4*pi*pow3(R/dx)/3 + 0.5)
        )
    );
    sphParticles ball;
    ball.setSize(pts.size());
    forAll(ball.x, p)
    {
        ball.x[p] = pts[p];
        ball.mass[p] = pow3(dx);
        ball.rho[p] = 1;
    }
    cellLinkedList neighbours(kernel.rSupport());
    labelList newToOld;
    neighbours.build(ball.x, newToOld);
    ball.reorder(newToOld);
    const scalarField V(ball.mass/ball.rho);
    scalarField c;
    vectorField g;
    sphTools::colourAndGradient(ball.x, V, neighbours, kernel, c, g);
    return sum(V*mag(g))/(4*pi*sqr(R));
}

} // End namespace Foam

#endif
