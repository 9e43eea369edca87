// The steps of the kick-drift-kick leapfrog and the stable time step
#include "sphSystem.H"
#include "mathematicalConstants.H"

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


void Foam::sphSystem::drift(const scalar dt)
{
    // The step's pair visits are counted from its drift on (the kicks
    // visit none)
    nPairs_ = 0;
    const label n = cloud_.size();
    vector* __restrict__ x = cloud_.x.data();
    const vector* __restrict__ U = cloud_.U.cdata();
    const vector* __restrict__ dxX = cloud_.dxXSPH.cdata();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        x[i] += dt*(U[i] + dxX[i]);
    }
}


void Foam::sphSystem::searchNeighbours()
{
    // A removal rebuilds the neighbour list itself
    if (!removeOutside())
    {
        updateNeighbours();
    }
}


void Foam::sphSystem::computeRates(const scalar halfDt)
{
    const tmp<scalarField> rhoPred(evaluateRates(halfDt));

    // The number-density form's summation density is that of the end of
    // the step (the kicks leave its rho alone)
    if (treatment_ != densityTreatment::continuity)
    {
        cloud_.rho = rhoPred;
    }
}


void Foam::sphSystem::shiftParticles()
{
    if (shifting_.active())
    {
        shifting_.apply
        (
            cloud_, treatment_ == densityTreatment::continuity
        );
    }
}


void Foam::sphSystem::endStep()
{
    ++stepIndex_;

    if
    (
        treatment_ == densityTreatment::continuity
     && reinit_->due(stepIndex_)
    )
    {
        reinitialiseDensity();
    }
}


void Foam::sphSystem::evolve(const scalar dt)
{
    const scalar halfDt = 0.5*dt;
    kick(halfDt);
    drift(dt);
    searchNeighbours();
    computeRates(halfDt);
    shiftParticles();
    kick(halfDt);
    endStep();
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

    // The models' own limits (capillary waves, viscous diffusion)
    const scalar rho0 = eos_->rho0();
    dt = min(dt, surfaceTension_->maxDeltaT(rho0, h));
    dt = min(dt, viscosity_->maxDeltaT(rho0, h));
    return dt;
}
