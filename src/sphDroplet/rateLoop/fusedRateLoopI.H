// The fused rate loop of Foam::fusedRateLoop, compiled for each term type
#include "alignedAllocator.H"

//- What the loop needs of particle j, packed in one cache line
struct alignas(64) Foam::fusedRateLoop::pairData
{
    scalar ux, uy, uz;
    scalar rho;
    scalar pTerm;     // p (continuity) or p/rho^2 (number density)
    scalar c;
    scalar m;
    scalar invRho;
};


template<bool Continuity, bool Viscous, bool XSPH, class Term>
Foam::label Foam::fusedRateLoop::loop(const Term& term) const
{
    const label n = cloud_.size();
    const sphKernel& kernel = kernel_;
    const scalar h = kernel.h();
    const scalar eta2 = 0.01*h*h;
    const scalar halfEps = 0.5*coeffs_.xsphEpsilon;
    const scalar alpha = coeffs_.alpha;
    const scalar beta = coeffs_.beta;
    const scalar twoMuMorris = coeffs_.twoMuMorris;
    const scalar xiMu = coeffs_.xiMu;
    const scalar W0 = kernel.Wtab(0);
    const vectorField& U = cloud_.U;
    const vectorField& dUdtOld = cloud_.dUdt;
    const scalar halfDt = halfDt_;
    const scalarField& rhoPred = rho_;

    const scalarField& p = cloud_.p;
    const scalarField& c = cloud_.c;
    const scalarField& m = cloud_.mass;

    alignedVector<pairData> pd(n);
    #pragma omp parallel for schedule(static)
    for (label j = 0; j < n; ++j)
    {
        pairData& d = pd[j];
        d.ux = U[j].x() + halfDt*dUdtOld[j].x();
        d.uy = U[j].y() + halfDt*dUdtOld[j].y();
        d.uz = U[j].z() + halfDt*dUdtOld[j].z();
        d.rho = rhoPred[j];
        d.pTerm = Continuity ? p[j] : p[j]/sqr(rhoPred[j]);
        d.c = c[j];
        d.m = m[j];
        d.invRho = 1/rhoPred[j];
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

            // Pressure coefficient: eq. (11) or eq. (16); the divisions
            // are the costly operations of a pair, so 1/rho is packed and
            // 1/(r^2 + eta^2) taken once for the viscous terms
            const scalar invRhoij = di.invRho*dj.invRho;
            scalar Pij =
                Continuity
              ? (di.pTerm + dj.pTerm)*invRhoij
              : di.pTerm + dj.pTerm;
            const scalar invR2 =
                (Viscous || twoMu > 0 || xiMu > 0) ? 1/(r2 + eta2) : 0;
            const scalar invRhoBar =
                (Viscous || XSPH) ? 2/(di.rho + dj.rho) : 0;

            // Monaghan's artificial viscosity, for approaching pairs
            if (Viscous && vr < 0)
            {
                const scalar mu = h*vr*invR2;
                Pij +=
                    (-alpha*0.5*(di.c + dj.c)*mu + beta*mu*mu)
                   *invRhoBar;
            }

            const scalar coef = dj.m*Pij*F;
            ax -= coef*rij.x();
            ay -= coef*rij.y();
            az -= coef*rij.z();
            de += 0.5*coef*vr;

            // Morris et al. (1997) laminar viscosity and its heat
            if (twoMu > 0)
            {
                const scalar cv = dj.m*twoMu*invRhoij*F*r2*invR2;
                ax += cv*vx;
                ay += cv*vy;
                az += cv*vz;
                de -= 0.5*cv*(vx*vx + vy*vy + vz*vz);
            }

            // Monaghan-Cleary-Gingold laminar viscosity (along x_ij) and
            // its heat
            if (xiMu > 0)
            {
                const scalar cm = dj.m*xiMu*invRhoij*vr*invR2*F;
                ax += cm*rij.x();
                ay += cm*rij.y();
                az += cm*rij.z();
                de -= 0.5*cm*vr;
            }

            if (Continuity)
            {
                drho += dj.m*dj.invRho*F*vr;
                nsum += W;
            }
            if (XSPH)
            {
                const scalar w = halfEps*dj.m*invRhoBar*W;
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

    return sum(nNeigh);
}


template<class Term>
Foam::label Foam::fusedRateLoop::run(const Term& term) const
{
    const bool continuity = coeffs_.continuity;
    const bool viscous = (coeffs_.alpha > 0 || coeffs_.beta > 0);
    const bool xsph = coeffs_.xsphEpsilon > 0;
    if (continuity)
    {
        if (viscous)
        {
            return xsph ? loop<true, true, true>(term)
                        : loop<true, true, false>(term);
        }
        return xsph ? loop<true, false, true>(term)
                    : loop<true, false, false>(term);
    }
    if (viscous)
    {
        return xsph ? loop<false, true, true>(term)
                    : loop<false, true, false>(term);
    }
    return xsph ? loop<false, false, true>(term)
                : loop<false, false, false>(term);
}
