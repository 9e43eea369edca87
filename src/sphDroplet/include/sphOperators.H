/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    Kernel sums that several models share.

SourceFiles
    sphOperators.C

\*---------------------------------------------------------------------------*/

#ifndef sphOperators_H
#define sphOperators_H

#include "vectorField.H"
#include "boolList.H"
#include "cellLinkedList.H"
#include "sphKernel.H"

namespace Foam
{
namespace sphTools
{

//- Gradient of the colour (particle concentration) sum_j V_j W_ij,
//  sum_j V_j grad_i W_ij, for the positions x sorted by the neighbour list:
//  minus the outward normal at a free surface
vectorField colourGradient
(
    const vectorField& x,
    const scalarField& V,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
);

//- The colour sum_j V_j W_ij (the particle itself included: about 1
//  inside, falling to about 1/2 at a free surface) and its gradient, in one
//  pair loop
void colourAndGradient
(
    const vectorField& x,
    const scalarField& V,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& c,
    vectorField& gradC
);

//- Divergence of the unit vectors nHat at the particles flagged valid,
//  renormalised by the kernel sum over the valid neighbours (Morris 2000),
//  0 at the others: the curvature of a surface of normals nHat
tmp<scalarField> normalDivergence
(
    const vectorField& x,
    const scalarField& V,
    const boolList& valid,
    const vectorField& nHat,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
);

} // End namespace sphTools
} // End namespace Foam

#endif
