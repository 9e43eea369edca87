#include "sphAtomicWrite.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "IOdictionary.H"
#include "DynamicList.H"

#include <dirent.h>

namespace
{
    const Foam::word stagingPrefix(".writing_");
}


Foam::fileName Foam::sphTools::beginTimeFolder(const Time& runTime)
{
    const fileName staging(runTime.path()/(stagingPrefix + runTime.timeName()));
    if (exists(staging, false, false))
    {
        rmDir(staging);
    }
    if (!mkDir(staging))
    {
        FatalErrorInFunction
            << "Cannot create the folder " << staging << nl
            << exit(FatalError);
    }
    return staging;
}


void Foam::sphTools::commitTimeFolder
(
    const Time& runTime,
    const fileName& staging
)
{
    // A rename does not replace a non-empty folder: the old one goes first,
    // so that a kill in between leaves no folder rather than a mixed one
    const fileName dir(runTime.timePath());
    if (exists(dir, false, false) && !rmDir(dir))
    {
        FatalErrorInFunction
            << "Cannot replace the folder " << dir << nl
            << exit(FatalError);
    }
    if (!mv(staging, dir))
    {
        FatalErrorInFunction
            << "Cannot rename " << staging << " to " << dir << nl
            << exit(FatalError);
    }
}


Foam::fileName Foam::sphTools::stagingFile(const fileName& file)
{
    return file.path()/("." + file.name() + ".writing");
}


void Foam::sphTools::commitFile(const fileName& file)
{
    if (!mv(stagingFile(file), file))
    {
        FatalErrorInFunction
            << "Cannot rename " << stagingFile(file) << " to " << file << nl
            << exit(FatalError);
    }
}


void Foam::sphTools::removeStaleStaging(const Time& runTime)
{
    // readDir skips hidden names, the staging folders among them
    DynamicList<fileName> stale;
    DIR* dirPtr = ::opendir(runTime.path().c_str());
    if (dirPtr)
    {
        while (const struct dirent* e = ::readdir(dirPtr))
        {
            const fileName name(e->d_name);
            if (name.startsWith(stagingPrefix))
            {
                stale.append(name);
            }
        }
        ::closedir(dirPtr);
    }
    for (const fileName& d : stale)
    {
        Info<< "Removing " << d << ", the incomplete write of an"
            << " interrupted run" << nl << endl;
        rmDir(runTime.path()/d);
    }
}


void Foam::sphTools::writeObjectTo
(
    const regIOobject& io,
    const fileName& file,
    const IOstream::streamFormat format,
    const IOstream::compressionType compression
)
{
    mkDir(file.path());
    OFstream os(file, format, IOstream::currentVersion, compression);
    os.precision(17);
    if (!os.good() || !io.writeHeader(os) || !io.writeData(os))
    {
        FatalErrorInFunction
            << "Cannot write " << file << nl << exit(FatalError);
    }
    IOobject::writeEndDivider(os);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot write " << file << nl << exit(FatalError);
    }
}


void Foam::sphTools::writeTimeDict(const Time& runTime, const fileName& dir)
{
    IOdictionary timeDict
    (
        IOobject
        (
            "time",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    timeDict.add("value", runTime.timeToUserTime(runTime.value()));
    timeDict.add("name", string(runTime.timeName()));
    timeDict.add("index", runTime.timeIndex());
    timeDict.add("deltaT", runTime.timeToUserTime(runTime.deltaTValue()));
    timeDict.add("deltaT0", runTime.timeToUserTime(runTime.deltaT0Value()));
    writeObjectTo
    (
        timeDict,
        dir/"uniform"/"time",
        IOstream::ASCII,
        IOstream::UNCOMPRESSED
    );
}
