#include "sphCloudIO.H"
#include "IOField.H"
#include "vectorIOField.H"
#include "scalarIOField.H"
#include "labelIOField.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "IFstream.H"
#include "cloud.H"
#include "passiveParticleCloud.H"
#include "IOPosition.H"
#include "sphAtomicWrite.H"
#include "OSspecific.H"

namespace
{

// Write one field of the cloud into the staging folder
template<class Type>
void writeField
(
    const Foam::Time& runTime,
    const Foam::fileName& local,
    const Foam::fileName& dir,
    const Foam::word& name,
    const Foam::List<Type>& values
)
{
    using namespace Foam;
    IOField<Type> field
    (
        IOobject
        (
            name,
            runTime.timeName(),
            local,
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        values
    );
    sphTools::writeObjectTo
    (
        field,
        dir/name,
        runTime.writeFormat(),
        runTime.writeCompression()
    );
}


// Read one field of the cloud, of size n; an optional one only if the time
// folder holds it
template<class Type>
void readField
(
    const Foam::Time& runTime,
    const Foam::fileName& local,
    const Foam::word& name,
    const Foam::label n,
    Foam::List<Type>& values,
    const bool optional = false
)
{
    using namespace Foam;
    IOobject io
    (
        name,
        runTime.timeName(),
        local,
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (optional && !io.typeHeaderOk<IOField<Type>>(true))
    {
        return;
    }
    IOField<Type> field(io);
    if (field.size() != n)
    {
        FatalErrorInFunction
            << "Field " << field.objectPath() << " has " << field.size()
            << " entries, but the cloud has " << n << " particles" << nl
            << exit(FatalError);
    }
    values.transfer(field);
}

} // End anonymous namespace


Foam::sphCloudIO::sphCloudIO(const Time& runTime, const word& cloudName)
:
    runTime_(runTime),
    cloudName_(cloudName)
{}


Foam::fileName Foam::sphCloudIO::cloudDir() const
{
    return cloud::prefix/cloudName_;
}


void Foam::sphCloudIO::write
(
    const sphParticles& cloud,
    const scalarField& p,
    const labelList& cells,
    const label stepIndex,
    const scalar deltaT
) const
{
    // Everything a restart reads is staged and renamed as the last step
    const fileName staging(sphTools::beginTimeFolder(runTime_));
    const fileName local(cloudDir());
    const fileName dir(staging/local);
    mkDir(dir);

    // positions: the legacy "(x y z) celli" records ParaView's reader needs
    {
        IOobject io
        (
            "positions",
            runTime_.timeName(),
            local,
            runTime_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        );
        OFstream os(dir/"positions");
        // Full precision: a restart must read back what was computed
        os.precision(17);
        io.writeHeader(os, "Cloud<sphParticle>");
        os  << cloud.size() << nl << token::BEGIN_LIST << nl;
        forAll(cloud.x, i)
        {
            os  << cloud.x[i] << token::SPACE << cells[i] << nl;
        }
        os  << token::END_LIST << nl;
        IOobject::writeEndDivider(os);
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << os.name() << nl << exit(FatalError);
        }
    }

    writeField(runTime_, local, dir, "U", cloud.U);
    writeField(runTime_, local, dir, "rho", cloud.rho);
    writeField(runTime_, local, dir, "p", p);
    writeField(runTime_, local, dir, "e", cloud.e);
    writeField(runTime_, local, dir, "mass", cloud.mass);
    writeField(runTime_, local, dir, "n", cloud.n);
    writeField(runTime_, local, dir, "dropId", cloud.dropId);
    writeField(runTime_, local, dir, "origId", cloud.origId);
    writeField(runTime_, local, dir, "dUdt", cloud.dUdt);
    writeField(runTime_, local, dir, "drhodt", cloud.drhodt);
    writeField(runTime_, local, dir, "dedt", cloud.dedt);
    writeField(runTime_, local, dir, "dxXSPH", cloud.dxXSPH);
    // The lagged normals' colour, where a surface force keeps one (a
    // restart then continues with it)
    if
    (
        cloud.size() && cloud.colour.size() == cloud.size()
     && min(cloud.colour) > 0
    )
    {
        writeField(runTime_, local, dir, "colour", cloud.colour);
        writeField(runTime_, local, dir, "gradColour", cloud.gradColour);
    }

    // Cloud properties, for decomposePar
    {
        IOdictionary props
        (
            IOobject
            (
                "cloudProperties",
                runTime_.timeName(),
                "uniform"/local,
                runTime_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        props.add("geometry", word("positions"));
        sphTools::writeObjectTo
        (
            props,
            staging/"uniform"/local/"cloudProperties",
            IOstream::ASCII,
            IOstream::UNCOMPRESSED
        );
    }

    // Integrator state
    {
        IOdictionary state
        (
            IOobject
            (
                "sphState",
                runTime_.timeName(),
                "uniform",
                runTime_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        state.add("time", runTime_.value());
        state.add("stepIndex", stepIndex);
        state.add("deltaT", deltaT);
        state.add("nParticles", cloud.size());
        sphTools::writeObjectTo
        (
            state,
            staging/"uniform"/"sphState",
            IOstream::ASCII,
            IOstream::UNCOMPRESSED
        );
    }

    // The time dictionary that Time::write would write in place
    sphTools::writeTimeDict(runTime_, staging);

    sphTools::commitTimeFolder(runTime_, staging);
    purge();
}


void Foam::sphCloudIO::purge() const
{
    // controlDict's purgeWrite, which Time::write would apply
    const label nKeep =
        runTime_.controlDict().getOrDefault<label>("purgeWrite", 0);
    if (nKeep <= 0)
    {
        return;
    }
    written_.push_back(runTime_.timePath());
    while (label(written_.size()) > nKeep)
    {
        rmDir(written_.front());
        written_.pop_front();
    }
}


bool Foam::sphCloudIO::found() const
{
    const fileName dir(runTime_.timePath()/cloudDir());
    return isFile(dir/"positions") || isFile(dir/"coordinates");
}


void Foam::sphCloudIO::read
(
    const polyMesh& mesh,
    sphParticles& cloud,
    label& stepIndex,
    scalar& deltaT,
    scalar& time
) const
{
    const fileName local(cloudDir());

    // This writer's positions, at full precision, are read as written (a
    // restart continues exactly); any other cloud (decomposePar's
    // barycentric coordinates, reconstructPar's positions) through
    // OpenFOAM's particle reader
    const fileName file(runTime_.timePath()/local/"positions");
    IOobject io
    (
        "positions",
        runTime_.timeName(),
        local,
        runTime_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    autoPtr<IFstream> isPtr;
    if (isFile(file))
    {
        isPtr.reset(new IFstream(file));
        if (!isPtr().good())
        {
            FatalErrorInFunction
                << "Cannot read the cloud positions " << file << nl
                << exit(FatalError);
        }
        io.readHeader(isPtr());
    }
    label n = 0;
    if (isPtr && io.headerClassName() == "Cloud<sphParticle>")
    {
        Istream& is = isPtr();
        is >> n;
        cloud.setSize(n);
        is.readBegin("positions");
        for (label i = 0; i < n; ++i)
        {
            label celli;
            is >> cloud.x[i] >> celli;
        }
        is.readEnd("positions");
        is.check(FUNCTION_NAME);
    }
    else
    {
        passiveParticleCloud particles
        (
            mesh, cloudName_, IDLList<passiveParticle>()
        );
        IOPosition<passiveParticleCloud> ioP
        (
            particles,
            isPtr
          ? cloud::geometryType::POSITIONS
          : cloud::geometryType::COORDINATES
        );
        Istream& is = ioP.readStream(word::null, true);
        ioP.readData(is, particles);
        ioP.close();
        n = particles.size();
        cloud.setSize(n);
        label i = 0;
        for (const passiveParticle& p : particles)
        {
            cloud.x[i++] = p.position();
        }
    }

    readField(runTime_, local, "U", n, cloud.U);
    readField(runTime_, local, "rho", n, cloud.rho);
    readField(runTime_, local, "e", n, cloud.e);
    readField(runTime_, local, "mass", n, cloud.mass);
    readField(runTime_, local, "dropId", n, cloud.dropId);
    readField(runTime_, local, "origId", n, cloud.origId);
    readField(runTime_, local, "dUdt", n, cloud.dUdt);
    readField(runTime_, local, "drhodt", n, cloud.drhodt);
    readField(runTime_, local, "dedt", n, cloud.dedt);
    readField(runTime_, local, "dxXSPH", n, cloud.dxXSPH);
    readField(runTime_, local, "n", n, cloud.n);
    readField(runTime_, local, "colour", n, cloud.colour, true);
    readField(runTime_, local, "gradColour", n, cloud.gradColour, true);

    IOdictionary state
    (
        IOobject
        (
            "sphState",
            runTime_.timeName(),
            "uniform",
            runTime_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    stepIndex = state.get<label>("stepIndex");
    deltaT = state.get<scalar>("deltaT");
    time = state.get<scalar>("time");
}
