/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphRunawayGuard

Description
    Stops a run whose state has run away before anything of it is written.
    After each step one pass over the cloud (maxima and a sum, no neighbour
    loop) checks for

      - non-finite positions, velocities, densities, energies or rates;
      - a density <= 0 or above maxDensityRatio rho0;
      - a speed above maxMach c0 (weakly compressible SPH needs u << c0);
      - an acceleration that moves a particle by more than h in one step,
        |a| dt^2 > h;
      - a loss of more than maxMassLoss of the mass present at the start
        (particles that left the mesh: drops that flew apart).

    Any of them is a FatalError naming the time, the step, the quantity and
    the likely remedy. Optional sub-dictionary of constant/sphProperties:

        runawayGuard
        {
            maxMach          1;    // |u|/c0
            maxDensityRatio  2;    // rho/rho0
            maxMassLoss      0.5;  // fraction of the mass at the start
        }

\*---------------------------------------------------------------------------*/

#ifndef sphRunawayGuard_H
#define sphRunawayGuard_H

#include "sphSystem.H"
#include "Time.H"

namespace Foam
{

class sphRunawayGuard
{
    // Private data

        const Time& runTime_;

        //- Name of the dictionary that holds the limits, for the messages
        const fileName dictName_;

        scalar maxMach_;
        scalar maxDensityRatio_;
        scalar maxMassLoss_;

        //- Mass of the cloud when the run (or restart) began [kg]
        scalar startMass_;

        //- Stable step of the state at the start, for the remedy [s]
        scalar startStableDeltaT_;

        scalar maxCo_;


    // Private member functions

        //- FatalError: the time, step, quantity and remedy
        void stop
        (
            const sphSystem& sph,
            const string& quantity,
            const string& remedy
        ) const;

        //- The remedy of a too-large time step
        string timeStepRemedy(const sphSystem& sph) const;


public:

    // Constructors

        //- Construct from constant/sphProperties and the system at the
        //  start of the run (after the particles were set up or read)
        sphRunawayGuard
        (
            const Time& runTime,
            const dictionary& sphDict,
            const sphSystem& sph,
            const scalar maxCo
        );


    // Member functions

        //- Check the state after a step (or at the start); FatalError on a
        //  runaway or non-finite state
        void check(const sphSystem& sph) const;
};

} // End namespace Foam

#endif
