/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::functionObjects::dropShape

Description
    Shape of the largest drop (cluster) over time, for oscillation and
    deformation studies: the principal semi-axes a >= b >= c of its
    equivalent ellipsoid (from the inertia tensor), its centre and its
    mass fraction, and its semi-axes along the fixed x, y and z (which,
    unlike the sorted a, b, c, follow an oscillation through the sphere).

    Output postProcessing/<name>/<startTime>/shape.dat:
        time a b c centre_x centre_y centre_z massFraction nClusters
        a_x a_y a_z

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_dropShape_H
#define functionObjects_dropShape_H

#include "sphFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

class dropShape
:
    public sphFunctionObject
{
public:

    TypeName("dropShape");

    dropShape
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
