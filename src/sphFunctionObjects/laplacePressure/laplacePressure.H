/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::functionObjects::laplacePressure

Description
    Surface tension from the Laplace pressure, as the paper measures it: the
    kernel-averaged pressure at the centre of each drop (cluster) against
    the far-field pressure (zero in vacuum), with the drop radius from its
    particle volume:

        sigma     = (p_centre - p_far) R/2    Young-Laplace, 3D sphere
        sigmaEq21 = (p_centre - p_far) R      the paper's eq. (21)

    and the Weber number of eq. (20), We = rho V_r^2 d/sigma, with each. The
    paper's We 4.5 for its coalescence run is with eq. (21); Young-Laplace
    halves sigma and doubles We (doc/validation.md, section 1).

    Output postProcessing/<name>/<startTime>/laplacePressure.dat:
        time, then for the (up to two) largest drops: p_centre, R, sigma,
        sigmaEq21; then We and WeEq21 of the largest drop.

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_laplacePressure_H
#define functionObjects_laplacePressure_H

#include "sphFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

class laplacePressure
:
    public sphFunctionObject
{
    //- Far-field pressure [Pa]
    scalar pFar_;

public:

    TypeName("laplacePressure");

    laplacePressure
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
