/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    The surface area each particle carries, a_i = V_i |grad c_i|/f, with the
    colour c = sum_j V_j W_ij of the case's kernel and V = m/rho, so that a
    cloud's sum is its area from the geometry alone, whatever its surface
    force. f is the sum of V |grad c| per unit area of a lattice ball at the
    case's spacing with the volume of its first drop, as the drops are made
    (dropletSet): the outer particles see only the inner part of the
    colour's fall, so f depends on the kernel and the resolution.

\*---------------------------------------------------------------------------*/

#ifndef sphModelFieldsSurfaceArea_H
#define sphModelFieldsSurfaceArea_H

#include "sphSystem.H"
#include "dropletSet.H"
#include "sphOperators.H"
#include "mathematicalConstants.H"

namespace Foam
{

//- Sum of V |grad c| over the cloud, V = m/rho, and each particle's term
inline scalar colourGradientSum
(
    const sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& terms
)
{
    const scalarField V(cloud.mass/cloud.rho);
    scalarField c;
    vectorField g;
    sphTools::colourAndGradient(cloud.x, V, neighbours, kernel, c, g);
    terms = V*mag(g);
    return sum(terms);
}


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
    scalarField terms;
    return colourGradientSum(ball, neighbours, kernel, terms)/(4*pi*sqr(R));
}


//- Each particle's area a_i = V_i |grad c_i|/f of the system's cloud
inline tmp<scalarField> surfaceArea(const sphSystem& sph, const scalar f)
{
    scalarField terms;
    colourGradientSum(sph.cloud(), sph.neighbours(), sph.kernel(), terms);
    return tmp<scalarField>(new scalarField(terms/f));
}

} // End namespace Foam

#endif
