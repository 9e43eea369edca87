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
        const word& fileName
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
