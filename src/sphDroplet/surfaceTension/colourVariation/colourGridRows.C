#include "colourGridRows.H"
#include "candidateFilter.H"

namespace Foam
{
namespace surfaceTensions
{
namespace
{

SPH_INLINE scalarPack loadPack(const scalar* p)
{
    scalarPack a;
    __builtin_memcpy(&a, p, sizeof(a));
    return a;
}

SPH_INLINE void addToPack(scalar* p, const scalarPack a)
{
    const scalarPack b = loadPack(p) + a;
    __builtin_memcpy(p, &b, sizeof(b));
}


//- op(base, k0, k1, rx, ry, z0) for the rows (i, j) that the support of x
//  crosses: its nodes base + k, k0 <= k <= k1, lie at (rx, ry, z0 + k D)
//  from x
template<class Op>
SPH_INLINE void forRows
(
    const colourGrid& s,
    const vector& x,
    const scalar rS,
    const Op& op
)
{
    const scalar D = s.D;
    const vector d = (x - s.origin)/D;
    const scalar rD = rS/D, rS2 = sqr(rS);
    const label i0 = max(label(0), label(std::ceil(d.x() - rD)));
    const label i1 = min(s.nx - 1, label(std::floor(d.x() + rD)));
    const label j0 = max(label(0), label(std::ceil(d.y() - rD)));
    const label j1 = min(s.ny - 1, label(std::floor(d.y() + rD)));
    const scalar z0 = s.origin.z() - x.z();
    for (label i = i0; i <= i1; ++i)
    {
        const scalar rx = s.origin.x() + D*i - x.x();
        for (label j = j0; j <= j1; ++j)
        {
            const scalar ry = s.origin.y() + D*j - x.y();
            const scalar a = rx*rx + ry*ry;
            if (a >= rS2)
            {
                continue;
            }
            // The chord of the support along z; a node on its ends has
            // W = F = 0, so rounding either way is harmless
            const scalar w = std::sqrt(rS2 - a)/D;
            const label k0 = max(label(0), label(std::ceil(d.z() - w)));
            const label k1 = min(s.nz - 1, label(std::floor(d.z() + w)));
            op(s.index(i, j, 0), k0, k1, rx, ry, z0);
        }
    }
}


template<bool Levels>
SPH_INLINE void scatterRows
(
    const colourGrid& s,
    const colourKernelShape& shape,
    const scalar rS,
    const vectorField& x,
    const scalarField& V,
    const label* order,
    const label n,
    scalar* gx,
    scalar* gy,
    scalar* gz,
    scalar* c
)
{
    const scalarPack lane = {0, 1, 2, 3, 4, 5, 6, 7};
    for (label o = 0; o < n; ++o)
    {
        const label j = order[o];
        const scalar Vj = V[j];
        forRows
        (
            s, x[j], rS,
            [&]
            (
                const label base, const label k0, const label k1,
                const scalar rx, const scalar ry, const scalar z0
            ) __attribute__((always_inline))
            {
                const scalar a = rx*rx + ry*ry;
                for (label k = k0; k <= k1; k += packWidth)
                {
                    const maskPack valid = firstLanes(k1 - k + 1);
                    const scalarPack rz = z0 + s.D*(lane + scalar(k));
                    scalarPack W, F, dF;
                    shape.WFdF(a + rz*rz, W, F, dF);
                    const scalarPack VF = select(valid, Vj*F, scalarPack{});
                    const label nk = base + k;
                    addToPack(gx + nk, VF*rx);
                    addToPack(gy + nk, VF*ry);
                    addToPack(gz + nk, VF*rz);
                    if (Levels)
                    {
                        addToPack(c + nk, select(valid, Vj*W, scalarPack{}));
                    }
                }
            }
        );
    }
}


template<bool Levels>
SPH_INLINE void gatherRows
(
    const colourGrid& s,
    const colourKernelShape& shape,
    const scalar rS,
    const vector& x,
    const scalar* qx,
    const scalar* qy,
    const scalar* qz,
    const scalar* s2,
    vector& hq,
    scalar& gq
)
{
    const scalarPack lane = {0, 1, 2, 3, 4, 5, 6, 7};
    scalarPack hx = {}, hy = {}, hz = {}, g = {};
    forRows
    (
        s, x, rS,
        [&]
        (
            const label base, const label k0, const label k1,
            const scalar rx, const scalar ry, const scalar z0
        ) __attribute__((always_inline))
        {
            const scalar a = rx*rx + ry*ry;
            for (label k = k0; k <= k1; k += packWidth)
            {
                const maskPack valid = firstLanes(k1 - k + 1);
                const scalarPack rz = z0 + s.D*(lane + scalar(k));
                scalarPack W, F, dF;
                shape.WFdF(a + rz*rz, W, F, dF);
                F = select(valid, F, scalarPack{});
                dF = select(valid, dF, scalarPack{});
                const label nk = base + k;
                if (Levels)
                {
                    const scalarPack s2F = loadPack(s2 + nk)*F;
                    hx += s2F*rx;
                    hy += s2F*ry;
                    hz += s2F*rz;
                    g += loadPack(s2 + nk)*select(valid, W, scalarPack{});
                }
                const scalarPack ux = loadPack(qx + nk);
                const scalarPack uy = loadPack(qy + nk);
                const scalarPack uz = loadPack(qz + nk);
                const scalarPack rq = rx*ux + ry*uy + rz*uz;
                const scalarPack c2 = 2*dF*rq;
                hx += F*ux + c2*rx;
                hy += F*uy + c2*ry;
                hz += F*uz + c2*rz;
                g += F*rq;
            }
        }
    );
    hq = vector(sumLanes(hx), sumLanes(hy), sumLanes(hz));
    gq = sumLanes(g);
}


// The same loops compiled for AVX-512, where the neighbour search runs
// on it (a pack is then one register), and for the baseline

SPH_TARGET_AVX512 void scatterAvx512
(
    const colourGrid& s, const colourKernelShape& shape, const scalar rS,
    const vectorField& x, const scalarField& V, const label* order,
    const label n, scalar* gx, scalar* gy, scalar* gz, scalar* c
)
{
    if (c)
    {
        scatterRows<true>(s, shape, rS, x, V, order, n, gx, gy, gz, c);
    }
    else
    {
        scatterRows<false>(s, shape, rS, x, V, order, n, gx, gy, gz, c);
    }
}

void scatterPortable
(
    const colourGrid& s, const colourKernelShape& shape, const scalar rS,
    const vectorField& x, const scalarField& V, const label* order,
    const label n, scalar* gx, scalar* gy, scalar* gz, scalar* c
)
{
    if (c)
    {
        scatterRows<true>(s, shape, rS, x, V, order, n, gx, gy, gz, c);
    }
    else
    {
        scatterRows<false>(s, shape, rS, x, V, order, n, gx, gy, gz, c);
    }
}

SPH_TARGET_AVX512 void gatherAvx512
(
    const colourGrid& s, const colourKernelShape& shape, const scalar rS,
    const vector& x, const scalar* qx, const scalar* qy, const scalar* qz,
    const scalar* s2, vector& hq, scalar& gq
)
{
    if (s2)
    {
        gatherRows<true>(s, shape, rS, x, qx, qy, qz, s2, hq, gq);
    }
    else
    {
        gatherRows<false>(s, shape, rS, x, qx, qy, qz, s2, hq, gq);
    }
}

void gatherPortable
(
    const colourGrid& s, const colourKernelShape& shape, const scalar rS,
    const vector& x, const scalar* qx, const scalar* qy, const scalar* qz,
    const scalar* s2, vector& hq, scalar& gq
)
{
    if (s2)
    {
        gatherRows<true>(s, shape, rS, x, qx, qy, qz, s2, hq, gq);
    }
    else
    {
        gatherRows<false>(s, shape, rS, x, qx, qy, qz, s2, hq, gq);
    }
}

} // End anonymous namespace
} // End namespace surfaceTensions
} // End namespace Foam


void Foam::surfaceTensions::scatterColour
(
    const colourGrid& s,
    const colourKernelShape& shape,
    const scalar rS,
    const vectorField& x,
    const scalarField& V,
    const label* order,
    const label n,
    scalar* gx,
    scalar* gy,
    scalar* gz,
    scalar* c
)
{
    (packsInOneRegister ? scatterAvx512 : scatterPortable)
    (
        s, shape, rS, x, V, order, n, gx, gy, gz, c
    );
}


void Foam::surfaceTensions::gatherColour
(
    const colourGrid& s,
    const colourKernelShape& shape,
    const scalar rS,
    const vector& x,
    const scalar* qx,
    const scalar* qy,
    const scalar* qz,
    const scalar* s2,
    vector& hq,
    scalar& gq
)
{
    (packsInOneRegister ? gatherAvx512 : gatherPortable)
    (
        s, shape, rS, x, qx, qy, qz, s2, hq, gq
    );
}
