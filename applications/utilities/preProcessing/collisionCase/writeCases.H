/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    The two cases of a collision, each from its template case folder
    (templates/sph, templates/vof): the template's files are copied, and
    those that depend on the collision are edited entry by entry.

SourceFiles
    writeCases.C

\*---------------------------------------------------------------------------*/

#ifndef writeCases_H
#define writeCases_H

#include "collisionSetup.H"
#include "fileName.H"

namespace Foam
{

//- Write the sphDropletFoam case (drops in vacuum) into dir
void writeSphCase
(
    const collisionSetup& c,
    const fileName& templates,
    const fileName& dir,
    const fileName& source
);

//- Write the interFoam case into dir: a wedge for a head-on collision, a
//  half domain with the symmetry plane z = 0 otherwise; returns its number
//  of cells
label writeVofCase
(
    const collisionSetup& c,
    const fileName& templates,
    const fileName& dir,
    const fileName& source
);

} // End namespace Foam

#endif
