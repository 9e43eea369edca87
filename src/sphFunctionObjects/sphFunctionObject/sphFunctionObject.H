/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::functionObjects::sphFunctionObject

Description
    Base of the function objects that analyse the SPH cloud: finds the
    cloud registered by sphDropletFoam and writes its time history to
    postProcessing/<name>/<startTime>/<fileName>.dat (OpenFOAM's writeFile).

    \verbatim
        cloud       sphCloud;   // optional, the default
    \endverbatim

    An entry that is neither one of OpenFOAM's function-object controls nor
    one of the object's own is refused (FatalIOError naming it), before the
    object writes anything.

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphFunctionObject_H
#define functionObjects_sphFunctionObject_H

#include "regionFunctionObject.H"
#include "writeFile.H"
#include "sphCloudObject.H"

namespace Foam
{
namespace functionObjects
{

class sphFunctionObject
:
    public regionFunctionObject,
    public writeFile
{
protected:

    //- Name of the cloud
    word cloudName_;

    //- The registered cloud
    const sphCloudObject& cloud() const;

    //- The dictionary, after checking that it holds only function-object
    //  controls and the given entries of the object
    static const dictionary& checked
    (
        const dictionary& dict,
        const wordList& entries
    );

    //- Write the header line of the history file
    void writeColumns(const string& columns);

    //- postProcessing/<name>/<startTime>
    fileName outputDir() const;


public:

    sphFunctionObject
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict,
        const word& fileName,
        const wordList& entries
    );

    virtual ~sphFunctionObject() = default;

    virtual bool read(const dictionary& dict);

    //- Nothing to write at write times by default
    virtual bool write()
    {
        return true;
    }
};

} // End namespace functionObjects
} // End namespace Foam

#endif
