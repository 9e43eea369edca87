/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::functionObjects::liquidRegions

Description
    The drops of an interFoam collision case measured as the solver's
    collisionOutcome measures the SPH cloud: connected liquid (cells with
    alpha >= threshold sharing a face, found by OpenFOAM's regionSplit),
    major drops of at least majorFraction of the smaller initial drop's
    volume, satellites smaller (at least 2 cells); volumes scaled to the
    whole domain (volumeScale: 360/wedge angle, or 2 for the half domain);
    with mirror, a region off the symmetry plane z = 0 has a mirror image
    and counts twice. The extents of the liquid in major drops: along x,
    and twice the largest distance from the x axis (with mirror: from the
    parallel axis through their centroid), each plus one cell.

    Writes postProcessing/<name>/<startTime>/liquidRegions.dat: time,
    nMajor, nSatellites, liquid volume, axial and radial extent.
    collisionCase writes its dictionary as system/liquidRegions, which
    sphVofCompare runs with postProcess -dict.

    \verbatim
    liquidRegions
    {
        type            liquidRegions;
        libs            (vofFunctionObjects);
        field           alpha.water;
        threshold       0.5;
        smallDiameter   3e-4;       // [m]
        majorFraction   0.1;
        volumeScale     72;
        mirror          false;
        cellSize        1e-5;       // [m]
    }
    \endverbatim

SourceFiles
    liquidRegions.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_liquidRegions_H
#define functionObjects_liquidRegions_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"

namespace Foam
{
namespace functionObjects
{

class liquidRegions
:
    public fvMeshFunctionObject,
    public writeFile
{
    word fieldName_;
    scalar threshold_;
    scalar smallDiameter_;
    scalar majorFraction_;
    scalar volumeScale_;
    bool mirror_;
    scalar cellSize_;

public:

    TypeName("liquidRegions");

    liquidRegions
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~liquidRegions() = default;

    virtual bool read(const dictionary& dict);

    virtual bool execute()
    {
        return true;
    }

    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
