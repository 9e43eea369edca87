/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphHistory

Description
    Time histories in OpenFOAM's function-object layout:
      - postProcessing/energy/<startTime>/energy.dat:
            time, kinetic, internal, total energy [J];
      - postProcessing/conservation/<startTime>/conservation.dat:
            time, total mass [kg], linear momentum [kg m/s], particle count.
    A restart starts new files under its own start time, as function objects
    do.

\*---------------------------------------------------------------------------*/

#ifndef sphHistory_H
#define sphHistory_H

#include "sphParticles.H"
#include "Time.H"
#include "OFstream.H"
#include "autoPtr.H"

namespace Foam
{

class sphHistory
{
    const Time& runTime_;
    autoPtr<OFstream> energyFile_;
    autoPtr<OFstream> conservationFile_;

public:

    explicit sphHistory(const Time& runTime);

    //- Append the current state
    void write(const sphParticles& cloud, const scalar surfaceEnergy);
};

} // End namespace Foam

#endif
