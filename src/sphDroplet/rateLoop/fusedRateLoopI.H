// The fused rate loop of Foam::fusedRateLoop, compiled for each term type
#include "alignedAllocator.H"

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

    workspace local;
    workspace& pd = workspace_ ? *workspace_ : local;
    pd.resize(n);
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

    // Sums of particle i, kept in registers over its neighbours: each lane
    // of a pack sums every 8th neighbour, and end() adds the lanes
    struct accumulator
    {
        const pairData& di;
        const sphKernel& kernel;
        const pairData* __restrict__ pdp;
        const Term& term;
        scalar h, eta2, halfEps, alpha, beta, twoMu, xiMu;
        scalarPack ax, ay, az;
        scalarPack de, drho, nsum;
        scalarPack xx, xy, xz;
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
            ax(), ay(), az(), de(), drho(), nsum(),
            xx(), xy(), xz(), count(0),
            t(term.begin(i))
        {}

        SPH_INLINE void addPack(const pairPack& p)
        {
            const scalarPack zero = {};
            scalarPack W, F;
            kernel.WF(p, W, F);

            // The 8 neighbours' records, one cache line each, transposed
            // into a pack per entry
            scalarPack dj[8];
            neighbourRecords(pdp, p, dj);
            const scalarPack& ujx = dj[0];
            const scalarPack& ujy = dj[1];
            const scalarPack& ujz = dj[2];
            const scalarPack& rhoj = dj[3];
            const scalarPack& pTermj = dj[4];
            const scalarPack& cj = dj[5];
            const scalarPack& mj = dj[6];
            const scalarPack& invRhoj = dj[7];
            const scalarPack& rx = p.rx;
            const scalarPack& ry = p.ry;
            const scalarPack& rz = p.rz;

            const scalarPack vx = di.ux - ujx;
            const scalarPack vy = di.uy - ujy;
            const scalarPack vz = di.uz - ujz;
            const scalarPack vr = vx*rx + vy*ry + vz*rz;

            // Pressure coefficient: eq. (11) or eq. (16); 1/rho is packed
            // and 1/(r^2 + eta^2) taken once for the viscous terms
            const scalarPack invRhoij = di.invRho*invRhoj;
            scalarPack Pij =
                Continuity
              ? (di.pTerm + pTermj)*invRhoij
              : di.pTerm + pTermj;
            const scalarPack invR2 = 1/(p.r2 + eta2);
            const scalarPack invRhoBar = 2/(di.rho + rhoj);

            // Monaghan's artificial viscosity, for approaching pairs
            if (Viscous)
            {
                const scalarPack mu = h*vr*invR2;
                Pij += select
                (
                    vr < 0,
                    (-alpha*0.5*(di.c + cj)*mu + beta*mu*mu)*invRhoBar,
                    zero
                );
            }

            const scalarPack coef = mj*Pij*F;
            ax -= coef*rx;
            ay -= coef*ry;
            az -= coef*rz;
            de += 0.5*coef*vr;

            // Morris et al. (1997) laminar viscosity and its heat
            if (twoMu > 0)
            {
                const scalarPack cv = mj*twoMu*invRhoij*F*p.r2*invR2;
                ax += cv*vx;
                ay += cv*vy;
                az += cv*vz;
                de -= 0.5*cv*(vx*vx + vy*vy + vz*vz);
            }

            // Monaghan-Cleary-Gingold laminar viscosity (along x_ij) and
            // its heat
            if (xiMu > 0)
            {
                const scalarPack cm = mj*xiMu*invRhoij*vr*invR2*F;
                ax += cm*rx;
                ay += cm*ry;
                az += cm*rz;
                de -= 0.5*cm*vr;
            }

            if (Continuity)
            {
                drho += mj*invRhoj*F*vr;
                nsum += W;
            }
            if (XSPH)
            {
                const scalarPack w = halfEps*mj*invRhoBar*W;
                xx -= w*vx;
                xy -= w*vy;
                xz -= w*vz;
            }
            term.addPack(t, p, W, F);
            count += p.n;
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
            dUdt[i] = vector(sumLanes(a.ax), sumLanes(a.ay), sumLanes(a.az));
            term.end(i, a.t, pdp[i].rho, dUdt[i]);
            dedt[i] = sumLanes(a.de);
            if (Continuity)
            {
                drhodt[i] = pdp[i].rho*sumLanes(a.drho);
                nd[i] = W0 + sumLanes(a.nsum);
            }
            else
            {
                drhodt[i] = 0;
            }
            dxXSPH[i] = vector(sumLanes(a.xx), sumLanes(a.xy), sumLanes(a.xz));
            nNeigh[i] = a.count;
        }
    };

    neighbours_.gatherPacks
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
