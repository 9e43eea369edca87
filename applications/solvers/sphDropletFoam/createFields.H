// Everything is read and checked here, before anything is written, so that
// bad input stops the run with existing results untouched.

Info<< "Reading sphProperties\n" << endl;
IOdictionary sphProperties
(
    IOobject
    (
        "sphProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

Info<< "Reading dropletProperties\n" << endl;
IOdictionary dropletProperties
(
    IOobject
    (
        "dropletProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

#include "checkInput.H"

const dropletSet drops(dropletProperties);

const bool adjustTimeStep =
    runTime.controlDict().getOrDefault<bool>("adjustTimeStep", true);
const scalar maxCo =
    runTime.controlDict().getOrDefault<scalar>("maxCo", 0.25);
const scalar maxDeltaT =
    runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);

// Steps land on the write times themselves (multiples of writeInterval)
const bool adjustableWrite =
    runTime.controlDict().get<word>("writeControl").startsWith("adjustable");
const scalar writeInterval =
    runTime.controlDict().get<scalar>("writeInterval");
if (!(maxCo > 0) || maxCo > 1)
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "Entry 'maxCo' in " << runTime.controlDict().name()
        << " must be in (0, 1], but is " << maxCo << nl
        << exit(FatalIOError);
}

const label logInterval = sphProperties.getOrDefault<label>("logInterval", 1);
if (logInterval < 1)
{
    FatalIOErrorInFunction(sphProperties)
        << "Entry 'logInterval' in " << sphProperties.name()
        << " must be >= 1, but is " << logInterval << nl
        << exit(FatalIOError);
}

// The processors' regions of a parallel run
const sphDecomposition decomposition(mesh);

const word cloudName("sphCloud");
const sphCloudIO cloudIO(runTime, cloudName);
const bool restarting = cloudIO.found();

// The SPH system first: its equation of state gives rho0 for the particles
sphSystem sph
(
    sphProperties,
    sphParticles(),
    drops.dx(),
    mesh.bounds()
);

if (restarting)
{
    Info<< "Reading cloud " << cloudName << " at time "
        << runTime.timeName() << nl << endl;
    label restartStep = 0;
    scalar restartDeltaT = runTime.deltaTValue();
    scalar restartTime = runTime.value();
    cloudIO.read(mesh, sph.cloud(), restartStep, restartDeltaT, restartTime);
    sph.restart(restartStep);

    // The exact time and step of the interrupted run, not their rounded
    // directory name, so that the continuation takes the same steps
    runTime.setTime(restartTime, runTime.timeIndex());
    runTime.setDeltaT(restartDeltaT, false);
    Info<< "Restart at step " << restartStep << " with "
        << returnReduce(sph.cloud().size(), sumOp<label>()) << " particles"
        << nl << endl;
}
else
{
    sph.cloud() = drops.particles(dropletProperties, mesh, sph.eos().rho0());
    decomposition.distribute(sph.cloud());
    decomposition.exchange(sph.cloud(), sph.haloWidth());
    sph.start();
    sph.dropHalo();
}

if (returnReduce(sph.cloud().size(), sumOp<label>()) == 0)
{
    FatalIOErrorInFunction(dropletProperties)
        << "No particles in " << dropletProperties.name() << nl
        << exit(FatalIOError);
}

const sphVTKWriter vtkWriter(runTime, cloudName);

// The cloud, registered for the function objects of controlDict
const sphCloudObject cloudObject
(
    IOobject
    (
        cloudName,
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        true
    ),
    sph,
    drops,
    decomposition
);
