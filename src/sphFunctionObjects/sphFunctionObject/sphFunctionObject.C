#include "sphFunctionObject.H"
#include "Time.H"

Foam::functionObjects::sphFunctionObject::sphFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict,
    const word& fileName
)
:
    regionFunctionObject(name, runTime, dict),
    writeFile(obr_, name, fileName, dict),
    cloudName_(dict.getOrDefault<word>("cloud", "sphCloud"))
{}


bool Foam::functionObjects::sphFunctionObject::read(const dictionary& dict)
{
    regionFunctionObject::read(dict);
    writeFile::read(dict);
    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");
    return true;
}


const Foam::sphCloudObject&
Foam::functionObjects::sphFunctionObject::cloud() const
{
    if (!obr_.foundObject<sphCloudObject>(cloudName_))
    {
        FatalErrorInFunction
            << "Function object " << name() << ": no SPH cloud '"
            << cloudName_ << "' (it is registered by sphDropletFoam)" << nl
            << exit(FatalError);
    }
    return obr_.lookupObject<sphCloudObject>(cloudName_);
}


void Foam::functionObjects::sphFunctionObject::writeColumns
(
    const string& columns
)
{
    file().precision(10);
    file() << "# " << columns.c_str() << endl;
}


Foam::fileName Foam::functionObjects::sphFunctionObject::outputDir() const
{
    const Time& runTime = time_;
    return baseFileDir()/prefix_/runTime.timeName(runTime.startTime().value());
}
