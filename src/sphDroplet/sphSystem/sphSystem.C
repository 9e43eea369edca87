#include "sphSystem.H"
#include "sphDictionaryCheck.H"
#include "Switch.H"

const Foam::Enum<Foam::sphSystem::densityTreatment>
Foam::sphSystem::densityTreatmentNames
({
    { densityTreatment::continuity, "continuity" },
    { densityTreatment::numberDensity, "numberDensity" },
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
    treatment_(densityTreatmentNames.get("densityTreatment", sphDict)),
    xsphEpsilon_(0),
    alpha_(0),
    beta_(0),
    internalEnergy_(sphDict.get<bool>("internalEnergy")),
    neighbours_(kernel_->rSupport()),
    domain_(domain),
    stepIndex_(0),
    nRemoved_(0),
    massRemoved_(0),
    nPairs_(0)
{
    sphTools::checkKeywords
    (
        sphDict,
        {
            "kernel", "hByDx", "densityTreatment", "densityReinitialisation",
            "XSPH", "artificialViscosity", "internalEnergy",
            "equationOfState", "logInterval"
        }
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

    const dictionary& avDict = sphDict.subDict("artificialViscosity");
    sphTools::checkKeywords(avDict, {"alpha", "beta"});
    alpha_ = avDict.get<scalar>("alpha");
    beta_ = avDict.get<scalar>("beta");
    if (alpha_ < 0 || beta_ < 0)
    {
        FatalIOErrorInFunction(avDict)
            << "Entries 'alpha' and 'beta' in " << avDict.name()
            << " must be >= 0, but are " << alpha_ << " and " << beta_ << nl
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
        << "Artificial viscosity: alpha " << alpha_ << ", beta " << beta_ << nl
        << "Internal energy equation: " << Switch(internalEnergy_) << nl
        << "Time integration: kick-drift-kick leapfrog" << nl
        << "Sound speed at rho0: " << eos_->c0() << " m/s" << endl;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sphSystem::updateNeighbours()
{
    labelList newToOld;
    neighbours_.build(cloud_.x, newToOld);
    cloud_.reorder(newToOld);
}


void Foam::sphSystem::computeRates
(
    const vectorField& Upred,
    scalarField& rhoPred,
    const scalarField& ePred
)
{
    const label n = cloud_.size();
    const sphKernel& kernel = *kernel_;
    const scalar r2Max = kernel.rSupport2();
    const scalar W0 = kernel.Wtab(0);
    const scalar h = kernel.h();
    const scalar eta2 = 0.01*h*h;
    const bool continuity = (treatment_ == densityTreatment::continuity);
    const bool viscous = (alpha_ > 0 || beta_ > 0);
    const scalar halfEps = 0.5*xsphEpsilon_;

    const vectorField& x = cloud_.x;
    const scalarField& m = cloud_.mass;

    // Number-density form (eqs. 6-7): rho = m n by summation
    if (!continuity)
    {
        scalarField& nd = cloud_.n;
        nd = W0;
        neighbours_.forEachNeighbour
        (
            x,
            r2Max,
            [&](const label i, const label, const vector&, const scalar r2)
            {
                nd[i] += kernel.Wtab(r2);
            }
        );
        rhoPred = m*nd;
    }

    scalarField& p = cloud_.p;
    scalarField& c = cloud_.c;
    for (label i = 0; i < n; ++i)
    {
        p[i] = eos_->p(rhoPred[i], ePred[i]);
        c[i] = eos_->c(rhoPred[i], ePred[i]);
    }

    vectorField& dUdt = cloud_.dUdt;
    scalarField& drhodt = cloud_.drhodt;
    scalarField& dedt = cloud_.dedt;
    vectorField& dxXSPH = cloud_.dxXSPH;
    scalarField& nd = cloud_.n;

    dUdt = Zero;
    drhodt = Zero;
    dedt = Zero;
    dxXSPH = Zero;
    if (continuity)
    {
        nd = W0;
    }
    labelList nNeigh(n, Zero);

    // Pressure terms divided by density, once per particle
    scalarField pByRho(n), pByRho2(n);
    for (label i = 0; i < n; ++i)
    {
        pByRho[i] = p[i]/rhoPred[i];
        pByRho2[i] = pByRho[i]/rhoPred[i];
    }

    neighbours_.forEachNeighbour
    (
        x,
        r2Max,
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            scalar W, F;
            kernel.WF(r2, W, F);

            const vector vij(Upred[i] - Upred[j]);
            const scalar vr = vij & rij;

            // Pressure coefficient: eq. (11) or eq. (16)
            scalar Pij =
                continuity
              ? (p[i] + p[j])/(rhoPred[i]*rhoPred[j])
              : pByRho2[i] + pByRho2[j];

            // Monaghan's artificial viscosity, for approaching pairs
            if (viscous && vr < 0)
            {
                const scalar mu = h*vr/(r2 + eta2);
                const scalar rhoBar = 0.5*(rhoPred[i] + rhoPred[j]);
                const scalar cBar = 0.5*(c[i] + c[j]);
                Pij += (-alpha_*cBar*mu + beta_*mu*mu)/rhoBar;
            }

            const scalar coef = m[j]*Pij*F;

            dUdt[i] -= coef*rij;
            dedt[i] += 0.5*coef*vr;

            if (continuity)
            {
                drhodt[i] += rhoPred[i]*m[j]/rhoPred[j]*F*vr;
                nd[i] += W;
            }

            if (halfEps > 0)
            {
                dxXSPH[i] -=
                    (halfEps*2*m[j]/(rhoPred[i] + rhoPred[j])*W)*vij;
            }

            ++nNeigh[i];
        }
    );

    if (!internalEnergy_)
    {
        dedt = Zero;
    }

    nPairs_ = sum(nNeigh);
}


Foam::label Foam::sphSystem::removeOutside()
{
    boolList keepFlags(cloud_.size(), true);
    forAll(cloud_.x, i)
    {
        keepFlags[i] = domain_.contains(cloud_.x[i]);
    }
    return removeParticles(keepFlags, "that left the mesh bounds");
}


void Foam::sphSystem::reinitialiseDensity()
{
    scalarField rhoNew;
    reinit_->correct(cloud_, neighbours_, *kernel_, rhoNew);
    cloud_.rho = rhoNew;

    // Rates consistent with the new density
    scalarField rhoPred(cloud_.rho);
    const vectorField U(cloud_.U);
    const scalarField e(cloud_.e);
    computeRates(U, rhoPred, e);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphSystem::start()
{
    stepIndex_ = 0;
    removeOutside();
    updateNeighbours();

    scalarField rhoPred(cloud_.rho);
    const vectorField U(cloud_.U);
    const scalarField e(cloud_.e);
    computeRates(U, rhoPred, e);
    if (treatment_ == densityTreatment::numberDensity)
    {
        cloud_.rho = rhoPred;
    }
}


void Foam::sphSystem::restart(const label stepIndex)
{
    stepIndex_ = stepIndex;
    updateNeighbours();
}


void Foam::sphSystem::evolve(const scalar dt)
{
    const scalar halfDt = 0.5*dt;
    const bool continuity = (treatment_ == densityTreatment::continuity);

    // Kick: half step with the rates of the last evaluation
    vectorField& U = cloud_.U;
    scalarField& rho = cloud_.rho;
    scalarField& e = cloud_.e;

    U += halfDt*cloud_.dUdt;
    e += halfDt*cloud_.dedt;
    if (continuity)
    {
        rho += halfDt*cloud_.drhodt;
    }

    // Drift, with the XSPH-corrected velocity
    cloud_.x += dt*(U + cloud_.dxXSPH);

    removeOutside();
    updateNeighbours();

    // Predicted end-of-step state for the new rates
    const vectorField Upred(U + halfDt*cloud_.dUdt);
    const scalarField ePred(e + halfDt*cloud_.dedt);
    scalarField rhoPred
    (
        continuity ? scalarField(rho + halfDt*cloud_.drhodt) : scalarField(rho)
    );

    computeRates(Upred, rhoPred, ePred);

    // Kick: second half step with the new rates
    U += halfDt*cloud_.dUdt;
    e += halfDt*cloud_.dedt;
    if (continuity)
    {
        rho += halfDt*cloud_.drhodt;
    }
    else
    {
        rho = rhoPred;
    }

    ++stepIndex_;

    if (continuity && reinit_->due(stepIndex_))
    {
        reinitialiseDensity();
    }
}


Foam::scalar Foam::sphSystem::stableDeltaT(const scalar maxCo) const
{
    const scalar h = kernel_->h();
    scalar sigMax = SMALL;
    scalar aMax2 = 0;
    forAll(cloud_.x, i)
    {
        // Sound speed of the current state, not the cached prediction, so
        // that a restart takes the same step
        const scalar ci = eos_->c(cloud_.rho[i], cloud_.e[i]);
        sigMax = max(sigMax, ci*(1 + 0.6*alpha_) + mag(cloud_.U[i]));
        aMax2 = max(aMax2, magSqr(cloud_.dUdt[i]));
    }

    scalar dt = maxCo*h/sigMax;
    if (aMax2 > 0)
    {
        dt = min(dt, 0.25*sqrt(h/sqrt(aMax2)));
    }
    return dt;
}


Foam::tmp<Foam::scalarField> Foam::sphSystem::pressure() const
{
    tmp<scalarField> tp(new scalarField(cloud_.size()));
    scalarField& p = tp.ref();
    forAll(p, i)
    {
        p[i] = eos_->p(cloud_.rho[i], cloud_.e[i]);
    }
    return tp;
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
    }
    return nOut;
}
