/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphVTKWriter

Description
    Writes the cloud as VTK XML PolyData with the VTK library: one binary
    .vtp per write time, VTK/<cloudName>_<time>.vtp (points, one vertex cell
    per particle, and the fields as point data), and the time collection
    VTK/<cloudName>.pvd, rebuilt from the .vtp files present so that a
    restart extends it.

\*---------------------------------------------------------------------------*/

#ifndef sphVTKWriter_H
#define sphVTKWriter_H

#include "sphParticles.H"
#include "Time.H"

namespace Foam
{

class sphVTKWriter
{
    const Time& runTime_;
    const word cloudName_;

    //- Rewrite the .pvd from the .vtp files in the VTK folder
    void writeCollection() const;

public:

    sphVTKWriter(const Time& runTime, const word& cloudName);

    //- Folder of the VTK files
    fileName dir() const;

    //- Write the cloud at the current time, with the pressure p of its
    //  state
    void write(const sphParticles& cloud, const scalarField& p) const;
};

} // End namespace Foam

#endif
