// The rates of the particles: the fused pair loop of the momentum,
// continuity, energy and XSPH equations with the surface-tension model's
// pair term (csf's curvature), or that model's own loops after it
#include "sphSystem.H"
#include "csfTerm.H"

#include <vector>

void Foam::sphSystem::evaluateRates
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

    // The surface-tension model's term joins the pair loop; a model without
    // one adds its acceleration after it
    const csfTerm* term =
        surfaceTension_->pairTerm(cloud_, rhoPred, neighbours_, kernel);
    if (term)
    {
        rateLoop(Upred, rhoPred, *term);
    }
    else
    {
        rateLoop(Upred, rhoPred, noPairTerm());
        surfaceTension_->addAcceleration
        (
            cloud_, rhoPred, neighbours_, kernel, cloud_.dUdt
        );
    }

    // Pair visits: the force loop, the density loop of numberDensity and
    // the surface-tension loops
    nPairs_ +=
        (
            (continuity ? 1 : 2)
          + (term ? surfaceTension_->nTermLoops() : surfaceTension_->nLoops())
        )*lastLoopPairs_;

    if (!internalEnergy_)
    {
        cloud_.dedt = Zero;
    }
}


template<class Term>
void Foam::sphSystem::rateLoop
(
    const vectorField& Upred,
    const scalarField& rhoPred,
    const Term& term
)
{
    // Specialised for the options so the inner loop has no branch
    const bool continuity = (treatment_ == densityTreatment::continuity);
    const bool viscous = (viscosity_->alpha() > 0 || viscosity_->beta() > 0);
    const bool xsph = xsphEpsilon_ > 0;
    if (continuity)
    {
        if (viscous)
        {
            xsph ? forceLoop<true, true, true>(Upred, rhoPred, term)
                 : forceLoop<true, true, false>(Upred, rhoPred, term);
        }
        else
        {
            xsph ? forceLoop<true, false, true>(Upred, rhoPred, term)
                 : forceLoop<true, false, false>(Upred, rhoPred, term);
        }
    }
    else
    {
        if (viscous)
        {
            xsph ? forceLoop<false, true, true>(Upred, rhoPred, term)
                 : forceLoop<false, true, false>(Upred, rhoPred, term);
        }
        else
        {
            xsph ? forceLoop<false, false, true>(Upred, rhoPred, term)
                 : forceLoop<false, false, false>(Upred, rhoPred, term);
        }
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


template<bool Continuity, bool Viscous, bool XSPH, class Term>
void Foam::sphSystem::forceLoop
(
    const vectorField& Upred,
    const scalarField& rhoPred,
    const Term& term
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
        const Term& term;
        scalar h, eta2, halfEps, alpha, beta, twoMu, xiMu;
        scalar ax, ay, az;
        scalar de, drho, nsum;
        scalar xx, xy, xz;
        label count;
        typename Term::accumulator t;

        accumulator
        (
            const pairData& di,
            const sphKernel& kernel,
            const pairData* __restrict__ pdp,
            const Term& term,
            const label i,
            scalar h, scalar eta2, scalar halfEps, scalar alpha, scalar beta,
            scalar twoMu, scalar xiMu
        )
        :
            di(di), kernel(kernel), pdp(pdp), term(term),
            h(h), eta2(eta2), halfEps(halfEps), alpha(alpha), beta(beta),
            twoMu(twoMu), xiMu(xiMu),
            ax(0), ay(0), az(0), de(0), drho(0), nsum(0),
            xx(0), xy(0), xz(0), count(0),
            t(term.begin(i))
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
            term.add(t, j, W, F, rij);
            ++count;
        }
    };

    struct gatherRates
    {
        const pairData* __restrict__ pdp;
        const sphKernel& kernel;
        const Term& term;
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
                pdp[i], kernel, pdp, term, i, h, eta2, halfEps, alpha, beta,
                twoMu, xiMu
            );
        }

        void end(const label i, const accumulator& a) const
        {
            dUdt[i] = vector(a.ax, a.ay, a.az);
            term.end(i, a.t, pdp[i].rho, dUdt[i]);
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
            pdp, kernel, term, h, eta2, halfEps, alpha, beta, twoMuMorris, xiMu,
            W0,
            dUdt, drhodt, dedt, dxXSPH, nd, nNeigh
        }
    );

    lastLoopPairs_ = sum(nNeigh);
}


void Foam::sphSystem::computeCurrentRates()
{
    scalarField rho(cloud_.rho);
    const vectorField U(cloud_.U);
    const scalarField e(cloud_.e);
    evaluateRates(U, rho, e);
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
