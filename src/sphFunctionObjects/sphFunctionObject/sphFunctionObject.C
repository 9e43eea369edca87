#include "sphFunctionObject.H"
#include "Time.H"
#include "sphDictionaryCheck.H"

Foam::functionObjects::sphFunctionObject::sphFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict,
    const word& fileName,
    const wordList& entries
)
:
    regionFunctionObject(name, runTime, checked(dict, entries)),
    writeFile(obr_, name, fileName, dict),
    cloudName_(dict.getOrDefault<word>("cloud", "sphCloud"))
{}


const Foam::dictionary& Foam::functionObjects::sphFunctionObject::checked
(
    const dictionary& dict,
    const wordList& entries
)
{
    // The controls functionObject, regionFunctionObject, writeFile and
    // functionObjectList read
    wordList allowed
    ({
        "type", "libs", "functionObjectLibs", "enabled", "log", "region",
        "timeStart", "timeEnd", "executeControl", "executeInterval",
        "writeControl", "writeInterval", "outputControl", "outputInterval",
        "writeToFile", "useUserTime", "writePrecision", "updateHeader",
        "cloud"
    });
    allowed.append(entries);
    sphTools::checkKeywords(dict, allowed);
    return dict;
}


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
