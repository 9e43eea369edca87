/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::functionObjects::regionVelocity

Description
    Speeds by region, to compare with the paper's velocity figures (its
    Figs. 3, 6, 8, 9 quote the speed in the contact zone, the interiors and
    near the edges):
      - contact: particles within contactWidth of the contact plane (the
        plane x = 0 of a head-on collision, moving with the centre of mass);
      - interior: particles closer to their cluster's centre than
        interiorFraction of the cluster's largest semi-axis, outside the
        contact zone;
      - edge: particles farther from their cluster's centre than
        edgeFraction of the largest distance of its particles.

    \verbatim
        contactWidth        3e-6;   // [m], default 2 dx
        interiorFraction    0.5;
        edgeFraction        0.8;
    \endverbatim

    Output postProcessing/<name>/<startTime>/regionVelocity.dat:
        time, then mean and max speed [m/s] and particle count of the
        contact zone, the interior and the edge.

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_regionVelocity_H
#define functionObjects_regionVelocity_H

#include "sphFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

class regionVelocity
:
    public sphFunctionObject
{
    scalar contactWidth_;
    scalar interiorFraction_;
    scalar edgeFraction_;

public:

    TypeName("regionVelocity");

    regionVelocity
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
