/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::functionObjects::kineticEnergy

Description
    The cloud's kinetic energy, split into that of the velocity the kernel
    resolves (its Shepard average) and that of the particles' fluctuation
    about it (kineticEnergySplit). An inviscid continuum keeps its kinetic
    energy in the resolved flow; the fluctuation is the part the particles
    have scattered into noise, which no longer drives the flow.

    \verbatim
        kineticEnergy
        {
            type            kineticEnergy;
            libs            (sphFunctionObjects);
            executeControl  timeStep;
            executeInterval 50;
        }
    \endverbatim

    Output postProcessing/<name>/<startTime>/kineticEnergy.dat:
        Time, kinetic, resolved, fluctuation [J] and fluctuation/kinetic.

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_kineticEnergy_H
#define functionObjects_kineticEnergy_H

#include "sphFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

class kineticEnergy
:
    public sphFunctionObject
{
public:

    TypeName("kineticEnergy");

    kineticEnergy
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual bool execute();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
