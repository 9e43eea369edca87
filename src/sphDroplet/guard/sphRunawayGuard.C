#include "sphRunawayGuard.H"
#include "PstreamReduceOps.H"
#include "sphDictionaryCheck.H"
#include "mathematicalConstants.H"

#include <cmath>

namespace
{

bool finite(const Foam::vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphRunawayGuard::sphRunawayGuard
(
    const Time& runTime,
    const dictionary& sphDict,
    const sphSystem& sph,
    const scalar maxCo
)
:
    runTime_(runTime),
    dictName_(sphDict.name()),
    maxMach_(1),
    maxDensityRatio_(2),
    maxMassLoss_(0.5),
    startMass_(returnReduce(sph.cloud().totalMass(), sumOp<scalar>())),
    startStableDeltaT_(sph.stableDeltaT(maxCo)),
    maxCo_(maxCo)
{
    const dictionary* dictPtr = sphDict.findDict("runawayGuard");
    if (dictPtr)
    {
        const dictionary& dict = *dictPtr;
        sphTools::checkKeywords
        (
            dict,
            {"maxMach", "maxDensityRatio", "maxMassLoss"}
        );
        maxMach_ = sphTools::getPositiveOrDefault(dict, "maxMach", maxMach_);
        maxDensityRatio_ =
            sphTools::getPositiveOrDefault
            (
                dict, "maxDensityRatio", maxDensityRatio_
            );
        maxMassLoss_ =
            sphTools::getPositiveOrDefault(dict, "maxMassLoss", maxMassLoss_);
        if (maxDensityRatio_ <= 1 || maxMassLoss_ > 1)
        {
            FatalIOErrorInFunction(dict)
                << "Entries of " << dict.name() << ": 'maxDensityRatio'"
                << " must be > 1 and 'maxMassLoss' in (0, 1], but are "
                << maxDensityRatio_ << " and " << maxMassLoss_ << nl
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::string Foam::sphRunawayGuard::timeStepRemedy(const sphSystem& sph) const
{
    OStringStream os;
    os  << "Likely remedy: a smaller time step. deltaT = "
        << runTime_.deltaTValue() << " s; the stable step of the state at"
        << " the start was " << startStableDeltaT_ << " s (maxCo "
        << maxCo_ << ")." << nl
        << "    Use 'adjustTimeStep yes' with 'maxCo' <= 0.3 in "
        << runTime_.controlDict().name() << ", or a smaller 'deltaT'." << nl
        << "    A stiffer liquid (a larger equationOfState c0 or"
        << " coefficients in " << dictName_ << ") needs a smaller step";
    if (sph.sigma() > 0)
    {
        const scalar h = sph.kernel().h();
        os  << "; with surface tension the step must also stay below"
            << " 0.25 sqrt(rho0 h^3/(2 pi sigma)) = "
            << 0.25*sqrt
               (
                   sph.eos().rho0()*pow3(h)
                  /(2*constant::mathematical::pi*sph.sigma())
               )
            << " s";
    }
    os  << ".";
    return os.str();
}


void Foam::sphRunawayGuard::stop
(
    const sphSystem& sph,
    const string& quantity,
    const string& remedy
) const
{
    FatalErrorInFunction
        << "Run stopped at time " << runTime_.timeName()
        << " s, step " << sph.stepIndex() << ": " << quantity.c_str() << nl
        << "    " << remedy.c_str() << nl
        << "    Nothing of this state is written; the last written time is"
        << " intact (startFrom latestTime continues from it)." << nl
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphRunawayGuard::check(const sphSystem& sph) const
{
    const sphParticles& c = sph.cloud();
    const label n = c.size();
    const scalar rho0 = sph.eos().rho0();

    scalar u2Max = 0, a2Max = 0, rhoMax = 0, rhoMin = GREAT, mass = 0;
    label nonFinite = 0;

    // One pass; max, min and a count are independent of the thread count
    #pragma omp parallel for schedule(static) \
        reduction(max: u2Max, a2Max, rhoMax) reduction(min: rhoMin) \
        reduction(+: nonFinite, mass)
    for (label i = 0; i < n; ++i)
    {
        const bool ok =
            finite(c.x[i]) && finite(c.U[i]) && finite(c.dUdt[i])
         && std::isfinite(c.rho[i]) && std::isfinite(c.e[i])
         && std::isfinite(c.drhodt[i]) && std::isfinite(c.dedt[i]);
        nonFinite += ok ? 0 : 1;
        u2Max = max(u2Max, magSqr(c.U[i]));
        a2Max = max(a2Max, magSqr(c.dUdt[i]));
        rhoMax = max(rhoMax, c.rho[i]);
        rhoMin = min(rhoMin, c.rho[i]);
        mass += c.mass[i];
    }
    // Over the processors of a parallel run
    reduce(nonFinite, sumOp<label>());
    reduce(u2Max, maxOp<scalar>());
    reduce(a2Max, maxOp<scalar>());
    reduce(rhoMax, maxOp<scalar>());
    reduce(rhoMin, minOp<scalar>());
    reduce(mass, sumOp<scalar>());
    const label nAll = returnReduce(n, sumOp<label>());

    if (nonFinite)
    {
        OStringStream os;
        os  << nonFinite << " of " << nAll << " particles hold non-finite"
            << " (NaN or Inf) positions, velocities, densities, energies or"
            << " rates";
        stop(sph, os.str(), timeStepRemedy(sph));
    }
    if (nAll && (rhoMin <= 0 || rhoMax > maxDensityRatio_*rho0))
    {
        OStringStream os;
        os  << "density range [" << rhoMin << ", " << rhoMax << "] kg/m^3"
            << " leaves (0, maxDensityRatio rho0] = (0, "
            << maxDensityRatio_*rho0 << "]";
        stop(sph, os.str(), timeStepRemedy(sph));
    }
    const scalar c0 = sph.eos().c0();
    if (sqrt(u2Max) > maxMach_*c0)
    {
        OStringStream os;
        os  << "max |u| = " << sqrt(u2Max) << " m/s exceeds maxMach c0 = "
            << maxMach_*c0 << " m/s";
        stop(sph, os.str(), timeStepRemedy(sph));
    }
    const scalar dt = runTime_.deltaTValue();
    const scalar h = sph.kernel().h();
    if (sqrt(a2Max)*sqr(dt) > h)
    {
        OStringStream os;
        os  << "max |a| = " << sqrt(a2Max) << " m/s^2 moves a particle by "
            << sqrt(a2Max)*sqr(dt) << " m in one step, more than h = " << h
            << " m";
        stop(sph, os.str(), timeStepRemedy(sph));
    }
    if (startMass_ > 0 && mass < (1 - maxMassLoss_)*startMass_)
    {
        OStringStream os;
        os  << "the cloud holds " << mass << " kg of the " << startMass_
            << " kg at the start: more than maxMassLoss = " << maxMassLoss_
            << " of it has left the mesh";
        stop
        (
            sph,
            os.str(),
            "Drops that fly apart are usually a runaway of a too-large time"
            " step (maxCo, deltaT in " + runTime_.controlDict().name()
          + "), or the mesh is too small for the collision"
            " (system/blockMeshDict)." + "\n    If the loss is expected,"
            " raise runawayGuard { maxMassLoss ...; } in " + dictName_ + "."
        );
    }
}
