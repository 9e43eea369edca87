/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    Writes that survive a kill: a time folder is written into a hidden
    staging folder, <case>/.writing_<time>, and renamed to <case>/<time> as
    the last step; single files (VTK) are written under a hidden name and
    renamed. A run killed while writing leaves the complete result or none,
    and startFrom latestTime continues from the last complete time (the
    staging folders' names are not times, so OpenFOAM ignores them).

\*---------------------------------------------------------------------------*/

#ifndef sphAtomicWrite_H
#define sphAtomicWrite_H

#include "Time.H"
#include "regIOobject.H"

namespace Foam
{
namespace sphTools
{

//- The hidden staging folder of the current time, emptied
fileName beginTimeFolder(const Time& runTime);

//- Rename the staging folder to the time folder (replacing an old one)
void commitTimeFolder(const Time& runTime, const fileName& staging);

//- Hidden name in the same folder under which file is written before the
//  rename
fileName stagingFile(const fileName& file);

//- Rename the hidden file to its final name
void commitFile(const fileName& file);

//- Remove staging folders left by a run killed while writing
void removeStaleStaging(const Time& runTime);

//- Write io (header, data, end divider) to the given file; FatalError if
//  the stream fails (a full disk)
void writeObjectTo
(
    const regIOobject& io,
    const fileName& file,
    const IOstream::streamFormat format,
    const IOstream::compressionType compression
);

//- The time dictionary <dir>/uniform/time, with the entries of
//  Time::writeTimeDict, which startFrom latestTime reads
void writeTimeDict(const Time& runTime, const fileName& dir);

} // End namespace sphTools
} // End namespace Foam

#endif
