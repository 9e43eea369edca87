/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::kineticEnergySplit

Description
    The kinetic energy of the cloud split into that of the flow the kernel
    resolves and that of the particles' motion about it:
        K   = sum_i m_i |u_i|^2/2
        Km  = sum_i m_i |ubar_i|^2/2,
              ubar_i = sum_j V_j u_j W_ij / sum_j V_j W_ij  (j = i included)
        Kf  = sum_i m_i |u_i - ubar_i|^2/2,   V = m/rho.
    ubar is the Shepard average, exact for a uniform velocity, so Kf is the
    particle-scale noise: energy a continuum flow would still hold as
    ordered motion, which an SPH cloud scatters into its particles (and its
    viscosities then turn into heat). Km + Kf differs from K by the cross
    term, so the three are reported apart.

SourceFiles
    kineticEnergySplit.C

\*---------------------------------------------------------------------------*/

#ifndef kineticEnergySplit_H
#define kineticEnergySplit_H

#include "vectorField.H"
#include "scalarField.H"

namespace Foam
{

class sphKernel;

struct kineticEnergySplit
{
    //- K, Km and Kf [J]
    scalar total = 0, resolved = 0, fluctuation = 0;

    //- The split of the particles' kinetic energy with the kernel's average
    static kineticEnergySplit of
    (
        const vectorField& x,
        const vectorField& U,
        const scalarField& mass,
        const scalarField& rho,
        const sphKernel& kernel
    );
};

} // End namespace Foam

#endif
