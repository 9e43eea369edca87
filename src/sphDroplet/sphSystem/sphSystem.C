#include "sphSystem.H"
#include "Pstream.H"
#include "sphDictionaryCheck.H"
#include "Switch.H"

const Foam::Enum<Foam::sphSystem::densityTreatment>
Foam::sphSystem::densityTreatmentNames
({
    { densityTreatment::continuity, "continuity" },
    { densityTreatment::numberDensity, "numberDensity" },
});


const Foam::wordList Foam::sphSystem::propertyNames
({
    "kernel", "hByDx", "densityTreatment", "densityReinitialisation",
    "XSPH", "artificialViscosity", "internalEnergy", "equationOfState",
    "logInterval", "surfaceTension", "viscosity", "particleShifting",
    "runawayGuard"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphSystem::sphSystem
(
    const dictionary& sphDict,
    sphParticles&& cloud,
    const scalar dx,
    const boundBox& domain
)
:
    cloud_(std::move(cloud)),
    kernel_(sphKernel::New(sphDict, dx)),
    eos_(equationOfState::New(sphDict.subDict("equationOfState"))),
    reinit_
    (
        densityReinitialisation::New
        (
            sphDict.subDict("densityReinitialisation")
        )
    ),
    surfaceTension_(surfaceTension::New(sphDict, dx)),
    viscosity_(viscosityModel::New(sphDict)),
    shifting_(sphDict),
    treatment_(densityTreatmentNames.get("densityTreatment", sphDict)),
    xsphEpsilon_(0),
    internalEnergy_(sphDict.get<bool>("internalEnergy")),
    neighbours_(kernel_->rSupport()),
    domain_(domain),
    stepIndex_(0),
    nRemoved_(0),
    massRemoved_(0),
    nPairs_(0),
    lastLoopPairs_(0),
    offsetReported_(false)
{
    sphTools::checkKeywords(sphDict, propertyNames);

    surfaceTension_->setNumberDensity
    (
        treatment_ == densityTreatment::numberDensity
    );

    const dictionary& xsphDict = sphDict.subDict("XSPH");
    sphTools::checkKeywords(xsphDict, {"epsilon"});
    xsphEpsilon_ = xsphDict.get<scalar>("epsilon");
    if (xsphEpsilon_ < 0 || xsphEpsilon_ > 1)
    {
        FatalIOErrorInFunction(xsphDict)
            << "Entry 'epsilon' in " << xsphDict.name()
            << " must be in [0, 1], but is " << xsphEpsilon_ << nl
            << exit(FatalIOError);
    }

    if (Pstream::parRun() && surfaceTension_->serialOnly())
    {
        const dictionary& stDict = sphDict.subDict("surfaceTension");
        FatalIOErrorInFunction(stDict)
            << "Entry 'model' in " << stDict.name() << ": "
            << stDict.get<word>("model") << " runs in serial only (its"
            << " surface energy and pressure are not yet split between"
            << " processors); run without -parallel, or use csf" << nl
            << exit(FatalIOError);
    }

    if
    (
        treatment_ == densityTreatment::numberDensity
     && reinit_->interval() > 0
    )
    {
        Info<< "Note: numberDensity computes the density by summation at"
            << " every step; densityReinitialisation is not needed" << endl;
    }

    Info<< "Density treatment: " << densityTreatmentNames[treatment_] << nl
        << "XSPH epsilon: " << xsphEpsilon_ << nl
        << "Internal energy equation: " << Switch(internalEnergy_) << nl
        << "Time integration: kick-drift-kick leapfrog" << nl
        << "Sound speed at rho0: " << eos_->c0() << " m/s" << endl;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sphSystem::reportPressureOffset()
{
    const scalar pOff = surfaceTension_->pressureOffset();
    if (offsetReported_ || pOff == 0)
    {
        return;
    }
    offsetReported_ = true;
    // The offset balances the cohesion of a pair-force surface tension; a
    // soft liquid does not keep the surface layer its calibration assumes
    const scalar ratio = pOff/(eos_->rho0()*sqr(eos_->c0()));
    Info<< "Surface-tension pressure offset " << pOff << " Pa = " << ratio
        << " rho0 c0^2 (the pairwiseForce Laplace pressure was measured 34%,"
        << " 13% and 7.5% below 2 sigma/R at 0.024, 0.006 and 0.0015:"
        << " tutorials/sphDropletFoam/validation/README.md)" << endl;
    if (ratio > 0.005)
    {
        WarningInFunction
            << "The surface tension's pressure offset is " << ratio
            << " of rho0 c0^2, above 0.005 (entry equationOfState/c0 = "
            << eos_->c0() << " m/s): a larger c0 brings sigma closer to the"
            << " one given" << endl;
    }
}


void Foam::sphSystem::updateNeighbours()
{
    labelList newToOld;
    neighbours_.build(cloud_.x, cloud_.origId, newToOld);
    cloud_.reorder(newToOld);
}


Foam::label Foam::sphSystem::removeOutside()
{
    const label n = cloud_.size();
    boolList keepFlags(n);
    bool allIn = true;
    #pragma omp parallel for reduction(&&: allIn) schedule(static)
    for (label i = 0; i < n; ++i)
    {
        keepFlags[i] = domain_.contains(cloud_.x[i]);
        allIn = allIn && keepFlags[i];
    }
    return allIn ? 0 : removeParticles(keepFlags, "that left the mesh bounds");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphSystem::start()
{
    stepIndex_ = 0;
    nPairs_ = 0;
    if (!removeOutside())
    {
        updateNeighbours();
    }
    computeCurrentRates();
}


void Foam::sphSystem::restart(const label stepIndex)
{
    stepIndex_ = stepIndex;
    updateNeighbours();
    // A model that calibrates does it from the set-up, as at the start
    surfaceTension_->prepare(cloud_, cloud_.rho, *kernel_);
}


Foam::tmp<Foam::scalarField> Foam::sphSystem::pressure() const
{
    tmp<scalarField> tp(new scalarField(cloud_.size()));
    scalarField& p = tp.ref();
    const label n = p.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        p[i] = eosPressure(cloud_.rho[i], cloud_.e[i]);
    }
    // The neighbour list is that of the current positions (rebuilt after
    // the drift of each step)
    surfaceTension_->addPressure
    (
        cloud_, cloud_.rho, neighbours_, kernel_(), p
    );
    return tp;
}


Foam::scalar Foam::sphSystem::haloWidth() const
{
    // The rates: the rate loop after the surface tension's own passes, or
    // those passes alone where the model adds its force after the loop
    const label nRates = max
    (
        1 + surfaceTension_->nTermLoops(),
        surfaceTension_->nLoops()
    );
    const label nChained = nRates + reinit_->nLoops();
    return nChained*kernel_->rSupport();
}


void Foam::sphSystem::dropHalo()
{
    if (!Pstream::parRun())
    {
        return;
    }
    boolList owned(cloud_.size());
    forAll(owned, i)
    {
        owned[i] = (cloud_.procId[i] == Pstream::myProcNo());
    }
    cloud_.keep(owned);
    updateNeighbours();
}


Foam::scalar Foam::sphSystem::surfaceEnergy() const
{
    return surfaceTension_->surfaceEnergy(cloud_, neighbours_, kernel_());
}


Foam::label Foam::sphSystem::removeParticles
(
    const boolList& keepFlags,
    const word& reason
)
{
    label nOut = 0;
    scalar mOut = 0;
    forAll(keepFlags, i)
    {
        if (!keepFlags[i])
        {
            ++nOut;
            mOut += cloud_.mass[i];
        }
    }
    if (nOut)
    {
        cloud_.keep(keepFlags);
        nRemoved_ += nOut;
        massRemoved_ += mOut;
        Info<< "    Removed " << nOut << " particles (mass " << mOut
            << " kg) " << reason.c_str() << endl;

        // Keep the neighbour list in step with the cloud
        updateNeighbours();
    }
    return nOut;
}
