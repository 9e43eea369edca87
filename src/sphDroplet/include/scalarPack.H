/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    Packs of 8 scalars (GCC vector extensions) for the pair loops: 8
    neighbours of a particle in the lanes of one pack. The operations are
    lane by lane IEEE operations, so a loop gives the same result bit for
    bit whether the compiler maps a pack to one AVX-512 register or to four
    SSE2 registers; the lanes' partial sums are added in a fixed order
    (sumLanes). Every function is inlined, so that it is compiled for the
    processor of the gather that calls it.

\*---------------------------------------------------------------------------*/

#ifndef scalarPack_H
#define scalarPack_H

#include "scalar.H"
#include "label.H"
#include <cstdint>

#define SPH_INLINE inline __attribute__((always_inline))

namespace Foam
{

//- Lanes of a pack
static const label packWidth = 8;

typedef double scalarPack
    __attribute__((vector_size(packWidth*sizeof(double))));

//- Lane masks (all bits set where true), as comparisons of packs give
typedef std::int64_t maskPack
    __attribute__((vector_size(packWidth*sizeof(std::int64_t))));

typedef std::int32_t labelPack
    __attribute__((vector_size(packWidth*sizeof(std::int32_t))));


//- The sum of the lanes, in a fixed order
SPH_INLINE scalar sumLanes(const scalarPack a)
{
    return ((a[0] + a[4]) + (a[2] + a[6])) + ((a[1] + a[5]) + (a[3] + a[7]));
}

//- A pack with value s in lane 0 and zeros elsewhere: a sum's start
SPH_INLINE scalarPack firstLane(const scalar s)
{
    scalarPack a = {};
    a[0] = s;
    return a;
}

//- a where mask, b elsewhere: by bits, since the compiler lowers ?: on
//  packs wider than the registers to a branch per lane
SPH_INLINE scalarPack select
(
    const maskPack mask,
    const scalarPack a,
    const scalarPack b
)
{
    return reinterpret_cast<scalarPack>
    (
        (reinterpret_cast<maskPack>(a) & mask)
      | (reinterpret_cast<maskPack>(b) & ~mask)
    );
}

//- All bits set in lanes 0 .. n-1: compared as doubles, which every x86-64
//  processor compares in registers (64-bit integers need SSE4.2)
SPH_INLINE maskPack firstLanes(const label n)
{
    const scalarPack lane = {0, 1, 2, 3, 4, 5, 6, 7};
    return lane < scalar(n);
}

//- Lane-wise square root (correctly rounded, as std::sqrt)
SPH_INLINE scalarPack sqrtLanes(const scalarPack a)
{
    scalarPack s = {};
    for (int l = 0; l < packWidth; ++l)
    {
        s[l] = __builtin_sqrt(a[l]);
    }
    return s;
}


//- The 8 neighbours j of particle i in one pack: their indices, x_ij and
//  r^2. Lanes past the last neighbour (valid false) repeat the first one,
//  so that every lane reads real data; the loops give them W = F = 0.
struct alignas(64) pairPack
{
    scalarPack rx, ry, rz, r2;
    maskPack valid;
    label j[packWidth];
    label n;
};


//- True where the gathers run on AVX-512 (set with candidateFilter's
//  choice): there a pack is one register and records are transposed in
//  registers; on narrower registers the compiler spills the 8-wide
//  shuffles to the stack, so lanes are loaded one by one from the records
extern const bool packsInOneRegister;


//- Record k of E records as lane k of E packs, one element at a time
template<int E>
SPH_INLINE void loadRecordLanes(const scalar* const rec[packWidth], scalarPack out[E])
{
    for (int e = 0; e < E; ++e)
    {
        scalarPack v = {};
        for (int l = 0; l < packWidth; ++l)
        {
            v[l] = rec[l][e];
        }
        out[e] = v;
    }
}


//- Record k of 8 records of 8 scalars (one cache line each) as lane k of
//  8 packs: element e of the records is pack e
SPH_INLINE void transposeRecords8(const scalar* const rec[packWidth], scalarPack out[8])
{
    scalarPack a[8];
    for (int l = 0; l < 8; ++l)
    {
        a[l] = *reinterpret_cast<const scalarPack*>(rec[l]);
    }
    const maskPack lo = {0, 8, 2, 10, 4, 12, 6, 14};
    const maskPack hi = {1, 9, 3, 11, 5, 13, 7, 15};
    scalarPack t[8];
    for (int l = 0; l < 4; ++l)
    {
        t[2*l] = __builtin_shuffle(a[2*l], a[2*l+1], lo);
        t[2*l+1] = __builtin_shuffle(a[2*l], a[2*l+1], hi);
    }
    const maskPack p0 = {0, 1, 8, 9, 4, 5, 12, 13};
    const maskPack p1 = {2, 3, 10, 11, 6, 7, 14, 15};
    scalarPack u[8];
    for (int l = 0; l < 2; ++l)
    {
        u[4*l] = __builtin_shuffle(t[4*l], t[4*l+2], p0);
        u[4*l+1] = __builtin_shuffle(t[4*l+1], t[4*l+3], p0);
        u[4*l+2] = __builtin_shuffle(t[4*l], t[4*l+2], p1);
        u[4*l+3] = __builtin_shuffle(t[4*l+1], t[4*l+3], p1);
    }
    const maskPack q0 = {0, 1, 2, 3, 8, 9, 10, 11};
    const maskPack q1 = {4, 5, 6, 7, 12, 13, 14, 15};
    for (int l = 0; l < 4; ++l)
    {
        out[l] = __builtin_shuffle(u[l], u[l+4], q0);
        out[l+4] = __builtin_shuffle(u[l], u[l+4], q1);
    }
}


//- Record k of 8 records of 4 scalars (32 bytes each) as lane k of 4 packs:
//  records l and l + 4 loaded as one pack, then the 4 x 4 blocks of the
//  halves transposed
SPH_INLINE void transposeRecords4(const scalar* const rec[packWidth], scalarPack out[4])
{
    typedef double halfPack __attribute__((vector_size(4*sizeof(double))));
    scalarPack b[4];
    for (int l = 0; l < 4; ++l)
    {
        halfPack lo, hi;
        __builtin_memcpy(&lo, rec[l], sizeof(halfPack));
        __builtin_memcpy(&hi, rec[l+4], sizeof(halfPack));
        b[l] = __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
    }
    const maskPack lo = {0, 8, 2, 10, 4, 12, 6, 14};
    const maskPack hi = {1, 9, 3, 11, 5, 13, 7, 15};
    const scalarPack t0 = __builtin_shuffle(b[0], b[1], lo);
    const scalarPack t1 = __builtin_shuffle(b[0], b[1], hi);
    const scalarPack t2 = __builtin_shuffle(b[2], b[3], lo);
    const scalarPack t3 = __builtin_shuffle(b[2], b[3], hi);
    const maskPack p0 = {0, 1, 8, 9, 4, 5, 12, 13};
    const maskPack p1 = {2, 3, 10, 11, 6, 7, 14, 15};
    out[0] = __builtin_shuffle(t0, t2, p0);
    out[1] = __builtin_shuffle(t1, t3, p0);
    out[2] = __builtin_shuffle(t0, t2, p1);
    out[3] = __builtin_shuffle(t1, t3, p1);
}


//- The records of a pack's neighbours, data[j] for its 8 j, transposed:
//  element e of the records as pack e (records of 8 or 4 scalars)
template<class Record>
SPH_INLINE void neighbourRecords
(
    const Record* data,
    const pairPack& p,
    scalarPack out[sizeof(Record)/sizeof(scalar)]
)
{
    static_assert
    (
        sizeof(Record) == 8*sizeof(scalar) || sizeof(Record) == 4*sizeof(scalar),
        "records of 8 or 4 scalars"
    );
    const scalar* rec[packWidth];
    for (int l = 0; l < packWidth; ++l)
    {
        rec[l] = reinterpret_cast<const scalar*>(&data[p.j[l]]);
    }
    if (!packsInOneRegister)
    {
        loadRecordLanes<sizeof(Record)/sizeof(scalar)>(rec, out);
    }
    else if (sizeof(Record) == 8*sizeof(scalar))
    {
        transposeRecords8(rec, out);
    }
    else
    {
        transposeRecords4(rec, out);
    }
}

} // End namespace Foam

#endif
