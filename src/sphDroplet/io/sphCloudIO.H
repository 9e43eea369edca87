/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphCloudIO

Description
    Writes and reads the particle cloud as an OpenFOAM lagrangian cloud,
    <time>/lagrangian/<cloudName>/, in the layout ParaView's built-in
    OpenFOAM reader shows:
      - positions: class Cloud<sphParticle>, records "(x y z) celli";
      - vector, scalar and label fields with one entry per particle:
        U, rho, p, e, mass, n (number density), dropId, origId;
      - the integrator's rates dUdt, drhodt, dedt and dxXSPH, which a restart
        needs to continue exactly;
      - <time>/uniform/lagrangian/<cloudName>/cloudProperties (geometry
        positions, for decomposePar) and <time>/uniform/sphState (the exact
        time value, the step index and the last time step).

    The time folder is staged and renamed as the last step (sphAtomicWrite),
    with the time dictionary uniform/time that Time::write would write, so a
    run killed while writing leaves the complete folder or none.

    The cloud is written with 17 significant digits in ascii (or in binary,
    following writeFormat), so a restart reads back the same numbers.

\*---------------------------------------------------------------------------*/

#ifndef sphCloudIO_H
#define sphCloudIO_H

#include "sphParticles.H"
#include "polyMesh.H"
#include "Time.H"

#include <deque>

namespace Foam
{

class sphCloudIO
{
    const Time& runTime_;
    const word cloudName_;

    //- Time folders written by this run, oldest first, for purgeWrite
    mutable std::deque<fileName> written_;

    //- Local path of the cloud, lagrangian/<cloudName>
    fileName cloudDir() const;

    //- Remove the oldest time folders beyond controlDict's purgeWrite
    void purge() const;

public:

    sphCloudIO(const Time& runTime, const word& cloudName);

    //- Write the cloud at the current time, with the pressure p of its
    //  state; cells holds the mesh cell of each particle
    void write
    (
        const sphParticles& cloud,
        const scalarField& p,
        const labelList& cells,
        const label stepIndex,
        const scalar deltaT
    ) const;

    //- Is there a cloud at the current time?
    bool found() const;

    //- Read the cloud at the current time; return the step index, the
    //  last time step and the exact time value from uniform/sphState
    void read
    (
        const polyMesh& mesh,
        sphParticles& cloud,
        label& stepIndex,
        scalar& deltaT,
        scalar& time
    ) const;
};

} // End namespace Foam

#endif
