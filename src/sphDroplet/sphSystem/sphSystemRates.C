// The rates of the particles: the fused pair loop (Foam::fusedRateLoop)
// with the surface-tension model's pair term, or that model's own loops
// after it
#include "sphSystem.H"
#include "sphPairTerm.H"

Foam::tmp<Foam::scalarField> Foam::sphSystem::evaluateRates
(
    const scalar halfDt
)
{
    const label n = cloud_.size();
    const sphKernel& kernel = *kernel_;
    const scalar r2Max = kernel.rSupport2();
    const scalar W0 = kernel.Wtab(0);
    const bool continuity = (treatment_ == densityTreatment::continuity);

    const vectorField& x = cloud_.x;
    const scalarField& m = cloud_.mass;

    tmp<scalarField> tRhoPred(new scalarField(n));
    scalarField& rhoPred = tRhoPred.ref();
    if (continuity)
    {
        const scalarField& rho = cloud_.rho;
        const scalarField& drhodt = cloud_.drhodt;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            rhoPred[i] = rho[i] + halfDt*drhodt[i];
        }
    }
    else
    {
        // Number-density form (eqs. 6-7): rho = m n by summation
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
    const scalarField& e = cloud_.e;
    const scalarField& dedt = cloud_.dedt;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar ePred = e[i] + halfDt*dedt[i];
        p[i] = eosPressure(rhoPred[i], ePred);
        c[i] = eos_->c(rhoPred[i], ePred);
    }

    // The surface-tension model's term joins the pair loop; a model without
    // one adds its acceleration after it
    const fusedRateLoop loop
    (
        cloud_,
        halfDt,
        rhoPred,
        neighbours_,
        kernel,
        fusedRateLoop::coefficients
        {
            continuity,
            viscosity_->alpha(),
            viscosity_->beta(),
            // Morris, and Monaghan-Cleary-Gingold with xi = 2(d + 2) (its
            // dissipation is then 2 mu e:e, see monaghanCleary.H)
            2*viscosity_->morrisMu(),
            10*viscosity_->monaghanClearyMu(),
            xsphEpsilon_
        },
        &rateWorkspace_
    );
    const sphPairTerm* term =
        surfaceTension_->pairTerm(cloud_, rhoPred, neighbours_, kernel);

    // The shifting's sums join the loop, beside the model's term
    const label shiftLoops =
        shifting_.active() ? shifting_.nLoops(cloud_) : 0;
    const shiftingTerm* shift =
        shifting_.active()
      ? &shifting_.term
        (
            cloud_, neighbours_, kernel,
            surfaceTension_->refreshesColourCache()
        )
      : nullptr;
    if (term)
    {
        lastLoopPairs_ = shift ? term->runIn(loop, *shift) : term->runIn(loop);
    }
    else
    {
        const noPairTerm none;
        lastLoopPairs_ =
            shift
          ? loop.run(pairTermPair<noPairTerm, shiftingTerm>{none, *shift})
          : loop.run(none);
        surfaceTension_->addAcceleration
        (
            cloud_, rhoPred, neighbours_, kernel, cloud_.dUdt
        );
    }

    // Pair visits: the force loop, the density loop of numberDensity, the
    // surface-tension loops and the shifting's colour pass of a first step
    nPairs_ +=
        (
            (continuity ? 1 : 2)
          + (term ? surfaceTension_->nTermLoops() : surfaceTension_->nLoops())
          + shiftLoops
        )*lastLoopPairs_;

    if (!internalEnergy_)
    {
        cloud_.dedt = Zero;
    }
    return tRhoPred;
}


void Foam::sphSystem::computeCurrentRates()
{
    const tmp<scalarField> rho(evaluateRates(0));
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
