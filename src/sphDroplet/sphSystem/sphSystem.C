#include "sphSystem.H"
#include "sphDictionaryCheck.H"
#include "Switch.H"
#include "mathematicalConstants.H"

#include <vector>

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
    sphTools::checkKeywords
    (
        sphDict,
        {
            "kernel", "hByDx", "densityTreatment", "densityReinitialisation",
            "XSPH", "artificialViscosity", "internalEnergy",
            "equationOfState", "logInterval", "surfaceTension", "viscosity",
            "particleShifting", "runawayGuard"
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
    const bool continuity = (treatment_ == densityTreatment::continuity);
    const bool viscous = (viscosity_->alpha() > 0 || viscosity_->beta() > 0);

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

    surfaceTension_->prepare(cloud_, rhoPred, kernel);
    reportPressureOffset();
    scalarField& p = cloud_.p;
    scalarField& c = cloud_.c;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        p[i] = eosPressure(rhoPred[i], ePred[i]);
        c[i] = eos_->c(rhoPred[i], ePred[i]);
    }

    // Pair loop, specialised for the options so the inner loop has no branch
    const bool xsph = xsphEpsilon_ > 0;
    if (continuity)
    {
        if (viscous)
        {
            xsph ? forceLoop<true, true, true>(Upred, rhoPred)
                 : forceLoop<true, true, false>(Upred, rhoPred);
        }
        else
        {
            xsph ? forceLoop<true, false, true>(Upred, rhoPred)
                 : forceLoop<true, false, false>(Upred, rhoPred);
        }
    }
    else
    {
        if (viscous)
        {
            xsph ? forceLoop<false, true, true>(Upred, rhoPred)
                 : forceLoop<false, true, false>(Upred, rhoPred);
        }
        else
        {
            xsph ? forceLoop<false, false, true>(Upred, rhoPred)
                 : forceLoop<false, false, false>(Upred, rhoPred);
        }
    }

    surfaceTension_->addAcceleration
    (
        cloud_, rhoPred, neighbours_, kernel, cloud_.dUdt
    );

    // Pair visits: the force loop, the density loop of numberDensity and
    // the surface-tension loops
    nPairs_ +=
        ((continuity ? 1 : 2) + surfaceTension_->nLoops())*lastLoopPairs_;

    if (!internalEnergy_)
    {
        cloud_.dedt = Zero;
    }
}


namespace
{

//- What a pair term needs of particle j, packed in one cache line
struct alignas(64) pairData
{
    Foam::scalar ux, uy, uz;
    Foam::scalar rho;
    Foam::scalar pTerm;     // p (continuity) or p/rho^2 (number density)
    Foam::scalar c;
    Foam::scalar m;
    Foam::scalar mByRho;
};

} // End anonymous namespace


template<bool Continuity, bool Viscous, bool XSPH>
void Foam::sphSystem::forceLoop
(
    const vectorField& Upred,
    const scalarField& rhoPred
)
{
    const label n = cloud_.size();
    const sphKernel& kernel = *kernel_;
    const scalar h = kernel.h();
    const scalar eta2 = 0.01*h*h;
    const scalar halfEps = 0.5*xsphEpsilon_;
    const scalar alpha = viscosity_->alpha();
    const scalar beta = viscosity_->beta();
    // Laminar pair terms: Morris, and Monaghan-Cleary-Gingold with
    // xi = 2(d + 2) (its dissipation is then 2 mu e:e, see monaghanCleary.H)
    const scalar twoMuMorris = 2*viscosity_->morrisMu();
    const scalar xiMu = 10*viscosity_->monaghanClearyMu();
    const scalar W0 = kernel.Wtab(0);

    const scalarField& p = cloud_.p;
    const scalarField& c = cloud_.c;
    const scalarField& m = cloud_.mass;

    std::vector<pairData> pd(n);
    #pragma omp parallel for schedule(static)
    for (label j = 0; j < n; ++j)
    {
        pairData& d = pd[j];
        d.ux = Upred[j].x();
        d.uy = Upred[j].y();
        d.uz = Upred[j].z();
        d.rho = rhoPred[j];
        d.pTerm = Continuity ? p[j] : p[j]/sqr(rhoPred[j]);
        d.c = c[j];
        d.m = m[j];
        d.mByRho = m[j]/rhoPred[j];
    }
    const pairData* __restrict__ pdp = pd.data();

    vectorField& dUdt = cloud_.dUdt;
    scalarField& drhodt = cloud_.drhodt;
    scalarField& dedt = cloud_.dedt;
    vectorField& dxXSPH = cloud_.dxXSPH;
    scalarField& nd = cloud_.n;
    labelList nNeigh(n);

    // Sums of particle i, kept in registers over its neighbours
    struct accumulator
    {
        const pairData& di;
        const sphKernel& kernel;
        const pairData* __restrict__ pdp;
        scalar h, eta2, halfEps, alpha, beta, twoMu, xiMu;
        scalar ax, ay, az;
        scalar de, drho, nsum;
        scalar xx, xy, xz;
        label count;

        accumulator
        (
            const pairData& di,
            const sphKernel& kernel,
            const pairData* __restrict__ pdp,
            scalar h, scalar eta2, scalar halfEps, scalar alpha, scalar beta,
            scalar twoMu, scalar xiMu
        )
        :
            di(di), kernel(kernel), pdp(pdp),
            h(h), eta2(eta2), halfEps(halfEps), alpha(alpha), beta(beta),
            twoMu(twoMu), xiMu(xiMu),
            ax(0), ay(0), az(0), de(0), drho(0), nsum(0),
            xx(0), xy(0), xz(0), count(0)
        {}

        inline void add(const label j, const vector& rij, const scalar r2)
        {
            const pairData& dj = pdp[j];
            scalar W, F;
            kernel.WF(r2, W, F);

            const scalar vx = di.ux - dj.ux;
            const scalar vy = di.uy - dj.uy;
            const scalar vz = di.uz - dj.uz;
            const scalar vr = vx*rij.x() + vy*rij.y() + vz*rij.z();

            // Pressure coefficient: eq. (11) or eq. (16)
            scalar Pij =
                Continuity
              ? (di.pTerm + dj.pTerm)/(di.rho*dj.rho)
              : di.pTerm + dj.pTerm;

            // Monaghan's artificial viscosity, for approaching pairs
            if (Viscous && vr < 0)
            {
                const scalar mu = h*vr/(r2 + eta2);
                Pij +=
                    (-alpha*0.5*(di.c + dj.c)*mu + beta*mu*mu)
                   /(0.5*(di.rho + dj.rho));
            }

            const scalar coef = dj.m*Pij*F;
            ax -= coef*rij.x();
            ay -= coef*rij.y();
            az -= coef*rij.z();
            de += 0.5*coef*vr;

            // Morris et al. (1997) laminar viscosity and its heat
            if (twoMu > 0)
            {
                const scalar cv =
                    dj.m*twoMu/(di.rho*dj.rho)*F*r2/(r2 + eta2);
                ax += cv*vx;
                ay += cv*vy;
                az += cv*vz;
                de -= 0.5*cv*(vx*vx + vy*vy + vz*vz);
            }

            // Monaghan-Cleary-Gingold laminar viscosity (along x_ij) and
            // its heat
            if (xiMu > 0)
            {
                const scalar cm =
                    dj.m*xiMu/(di.rho*dj.rho)*vr/(r2 + eta2)*F;
                ax += cm*rij.x();
                ay += cm*rij.y();
                az += cm*rij.z();
                de -= 0.5*cm*vr;
            }

            if (Continuity)
            {
                drho += dj.mByRho*F*vr;
                nsum += W;
            }
            if (XSPH)
            {
                const scalar w = halfEps*2*dj.m/(di.rho + dj.rho)*W;
                xx -= w*vx;
                xy -= w*vy;
                xz -= w*vz;
            }
            ++count;
        }
    };

    struct gatherRates
    {
        const pairData* __restrict__ pdp;
        const sphKernel& kernel;
        scalar h, eta2, halfEps, alpha, beta, twoMu, xiMu, W0;
        vectorField& dUdt;
        scalarField& drhodt;
        scalarField& dedt;
        vectorField& dxXSPH;
        scalarField& nd;
        labelList& nNeigh;

        accumulator begin(const label i) const
        {
            return accumulator
            (
                pdp[i], kernel, pdp, h, eta2, halfEps, alpha, beta, twoMu,
                xiMu
            );
        }

        void end(const label i, const accumulator& a) const
        {
            dUdt[i] = vector(a.ax, a.ay, a.az);
            dedt[i] = a.de;
            if (Continuity)
            {
                drhodt[i] = pdp[i].rho*a.drho;
                nd[i] = W0 + a.nsum;
            }
            else
            {
                drhodt[i] = 0;
            }
            dxXSPH[i] = vector(a.xx, a.xy, a.xz);
            nNeigh[i] = a.count;
        }
    };

    neighbours_.gather
    (
        cloud_.x,
        kernel.rSupport2(),
        gatherRates
        {
            pdp, kernel, h, eta2, halfEps, alpha, beta, twoMuMorris, xiMu,
            W0,
            dUdt, drhodt, dedt, dxXSPH, nd, nNeigh
        }
    );

    lastLoopPairs_ = sum(nNeigh);
}


Foam::label Foam::sphSystem::removeOutside()
{
    boolList keepFlags(cloud_.size(), true);
    bool allIn = true;
    forAll(cloud_.x, i)
    {
        keepFlags[i] = domain_.contains(cloud_.x[i]);
        allIn = allIn && keepFlags[i];
    }
    return allIn ? 0 : removeParticles(keepFlags, "that left the mesh bounds");
}


void Foam::sphSystem::computeCurrentRates()
{
    scalarField rho(cloud_.rho);
    const vectorField U(cloud_.U);
    const scalarField e(cloud_.e);
    computeRates(U, rho, e);
    if (treatment_ == densityTreatment::numberDensity)
    {
        cloud_.rho = rho;
    }
}


void Foam::sphSystem::reinitialiseDensity()
{
    scalarField rhoNew;
    reinit_->correct(cloud_, neighbours_, *kernel_, rhoNew);
    nPairs_ += reinit_->nLoops()*lastLoopPairs_;
    cloud_.rho = rhoNew;

    // Rates consistent with the new density
    computeCurrentRates();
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


void Foam::sphSystem::kick(const scalar halfDt)
{
    const bool continuity = (treatment_ == densityTreatment::continuity);
    const label n = cloud_.size();
    vector* __restrict__ U = cloud_.U.data();
    scalar* __restrict__ rho = cloud_.rho.data();
    scalar* __restrict__ e = cloud_.e.data();
    const vector* __restrict__ dUdt = cloud_.dUdt.cdata();
    const scalar* __restrict__ drhodt = cloud_.drhodt.cdata();
    const scalar* __restrict__ dedt = cloud_.dedt.cdata();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        U[i] += halfDt*dUdt[i];
        e[i] += halfDt*dedt[i];
        if (continuity)
        {
            rho[i] += halfDt*drhodt[i];
        }
    }
}


void Foam::sphSystem::evolve(const scalar dt)
{
    const scalar halfDt = 0.5*dt;
    const bool continuity = (treatment_ == densityTreatment::continuity);
    nPairs_ = 0;

    // Kick: half step with the rates of the last evaluation; drift with
    // the XSPH-corrected velocity
    kick(halfDt);
    {
        const label n0 = cloud_.size();
        vector* __restrict__ x = cloud_.x.data();
        const vector* __restrict__ U = cloud_.U.cdata();
        const vector* __restrict__ dxX = cloud_.dxXSPH.cdata();

        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n0; ++i)
        {
            x[i] += dt*(U[i] + dxX[i]);
        }
    }

    // A removal rebuilds the neighbour list itself
    if (!removeOutside())
    {
        updateNeighbours();
    }
    if (shifting_.active())
    {
        shifting_.shift(cloud_, neighbours_, *kernel_);
        nPairs_ += shifting_.nLoops()*lastLoopPairs_;
    }

    // Predicted end-of-step state for the new rates
    const label n = cloud_.size();
    vectorField Upred(n);
    scalarField ePred(n), rhoPred(n);
    {
        const vectorField& U = cloud_.U;
        const scalarField& rho = cloud_.rho;
        const scalarField& e = cloud_.e;
        const vectorField& dUdt = cloud_.dUdt;
        const scalarField& drhodt = cloud_.drhodt;
        const scalarField& dedt = cloud_.dedt;

        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            Upred[i] = U[i] + halfDt*dUdt[i];
            ePred[i] = e[i] + halfDt*dedt[i];
            rhoPred[i] = continuity ? rho[i] + halfDt*drhodt[i] : rho[i];
        }
    }

    computeRates(Upred, rhoPred, ePred);

    // Kick: second half step with the new rates
    kick(halfDt);
    if (!continuity)
    {
        cloud_.rho = rhoPred;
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
    const scalar alpha = viscosity_->alpha();
    scalar sigMax = SMALL;
    scalar aMax2 = 0;
    const label n = cloud_.size();

    // max is independent of the order: the same on any thread count
    #pragma omp parallel for reduction(max: sigMax, aMax2) schedule(static)
    for (label i = 0; i < n; ++i)
    {
        // Sound speed of the current state, not the cached prediction, so
        // that a restart takes the same step
        const scalar ci = eos_->c(cloud_.rho[i], cloud_.e[i]);
        sigMax = max(sigMax, ci*(1 + 0.6*alpha) + mag(cloud_.U[i]));
        aMax2 = max(aMax2, magSqr(cloud_.dUdt[i]));
    }

    scalar dt = maxCo*h/sigMax;
    if (aMax2 > 0)
    {
        dt = min(dt, 0.25*sqrt(h/sqrt(aMax2)));
    }

    // Capillary and viscous limits
    const scalar rho0 = eos_->rho0();
    const scalar sigma = surfaceTension_->sigma();
    if (sigma > 0)
    {
        dt = min
        (
            dt,
            0.25*sqrt(rho0*pow3(h)/(2*constant::mathematical::pi*sigma))
        );
    }
    const scalar mu = viscosity_->mu();
    if (mu > 0)
    {
        dt = min(dt, 0.125*sqr(h)*rho0/mu);
    }
    return dt;
}


Foam::tmp<Foam::scalarField> Foam::sphSystem::pressure() const
{
    tmp<scalarField> tp(new scalarField(cloud_.size()));
    scalarField& p = tp.ref();
    forAll(p, i)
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
