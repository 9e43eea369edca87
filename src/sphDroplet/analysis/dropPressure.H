/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    Kernel-averaged (Shepard) pressure at a point, from the particles of one
    cluster, and the radius of a cluster from its particle volumes:

        p(c) = sum_j V_j p_j W(c - x_j) / sum_j V_j W(c - x_j),  V_j = m_j/rho_j
        R = (3/(4 pi) sum_j V_j)^(1/3)

    Young-Laplace in 3D: p_centre - p_far = 2 sigma/R; the paper's eq. (21)
    writes sigma/R, which doubles sigma and halves We. In vacuum p_far = 0.

\*---------------------------------------------------------------------------*/

#ifndef dropPressure_H
#define dropPressure_H

#include "sphParticles.H"
#include "sphKernel.H"
#include "point.H"

namespace Foam
{
namespace dropPressure
{

//- Pressure at c averaged over the particles of cluster k
scalar centrePressure
(
    const sphParticles& cloud,
    const scalarField& p,
    const sphKernel& kernel,
    const labelList& clusterOf,
    const label k,
    const point& c
);

//- Radius of the sphere of the volume of cluster k
scalar clusterRadius
(
    const sphParticles& cloud,
    const labelList& clusterOf,
    const label k
);

} // End namespace dropPressure
} // End namespace Foam

#endif
