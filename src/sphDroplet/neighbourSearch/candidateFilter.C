// r2 must be the portable loop's product and sums, not a fused multiply-add
#pragma GCC optimize("fp-contract=off")

#include "candidateFilter.H"
#include "scalarPack.H"
#include <cstdlib>
#include <string>
#include <immintrin.h>

// The vector filters load the stored positions as packed doubles and write
// the indices as 32-bit integers
static_assert(sizeof(Foam::vector) == 3*sizeof(double), "packed vectors");
static_assert(sizeof(Foam::label) == 4, "32-bit labels");


Foam::label Foam::candidateFilter::portable
(
    const vector& p,
    const label i,
    const vector* __restrict__ x,
    const label* rBegin,
    const label* rEnd,
    const label nRanges,
    const scalar r2Max,
    label* __restrict__ nb,
    scalar* __restrict__ nr2
)
{
    const scalar xi = p.x(), yi = p.y(), zi = p.z();

    // Branch-free: the test is taken about one time in four, which a
    // branch would mispredict
    label k = 0;
    for (label r = 0; r < nRanges; ++r)
    {
        const label jEnd = rEnd[r];
        for (label j = rBegin[r]; j < jEnd; ++j)
        {
            const scalar dx = xi - x[j].x();
            const scalar dy = yi - x[j].y();
            const scalar dz = zi - x[j].z();
            const scalar r2 = dx*dx + dy*dy + dz*dz;
            nb[k] = j;
            nr2[k] = r2;
            k += (r2 < r2Max) & (j != i);
        }
    }
    return k;
}


__attribute__((target("avx512f,avx512vl,popcnt")))
Foam::label Foam::candidateFilter::avx512
(
    const vector& p,
    const label i,
    const vector* __restrict__ x,
    const label* rBegin,
    const label* rEnd,
    const label nRanges,
    const scalar r2Max,
    label* __restrict__ nb,
    scalar* __restrict__ nr2
)
{
    const __m512d xi = _mm512_set1_pd(p.x());
    const __m512d yi = _mm512_set1_pd(p.y());
    const __m512d zi = _mm512_set1_pd(p.z());
    const __m512d lim = _mm512_set1_pd(r2Max);
    const __m256i self = _mm256_set1_epi32(i);
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);

    // Eight stored points are three registers A B C of x y z x y z ...:
    // x_k is element 3k, y_k 3k + 1, z_k 3k + 2 of A|B|C, picked from A|B
    // first and then from C
    const __m512i xAB = _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0);
    const __m512i xC = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13);
    const __m512i yAB = _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0);
    const __m512i yC = _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14);
    const __m512i zAB = _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0);
    const __m512i zC = _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15);

    label k = 0;
    for (label r = 0; r < nRanges; ++r)
    {
        const label jEnd = rEnd[r];
        for (label j = rBegin[r]; j < jEnd; j += 8)
        {
            const label n = jEnd - j < 8 ? jEnd - j : 8;
            const double* s = &x[j].x();
            __m512d A, B, C;
            if (n == 8)
            {
                A = _mm512_loadu_pd(s);
                B = _mm512_loadu_pd(s + 8);
                C = _mm512_loadu_pd(s + 16);
            }
            else
            {
                // Masked loads do not touch the memory past the range
                const int d = 3*n;
                A = _mm512_maskz_loadu_pd(__mmask8((1u << (d < 8 ? d : 8)) - 1), s);
                B = _mm512_maskz_loadu_pd
                (
                    __mmask8((1u << (d > 16 ? 8 : d > 8 ? d - 8 : 0)) - 1), s + 8
                );
                C = _mm512_maskz_loadu_pd
                (
                    __mmask8((1u << (d > 16 ? d - 16 : 0)) - 1), s + 16
                );
            }
            const __m512d X = _mm512_permutex2var_pd
            (
                _mm512_permutex2var_pd(A, xAB, B), xC, C
            );
            const __m512d Y = _mm512_permutex2var_pd
            (
                _mm512_permutex2var_pd(A, yAB, B), yC, C
            );
            const __m512d Z = _mm512_permutex2var_pd
            (
                _mm512_permutex2var_pd(A, zAB, B), zC, C
            );
            const __m512d dx = _mm512_sub_pd(xi, X);
            const __m512d dy = _mm512_sub_pd(yi, Y);
            const __m512d dz = _mm512_sub_pd(zi, Z);
            const __m512d r2 = _mm512_add_pd
            (
                _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                _mm512_mul_pd(dz, dz)
            );
            const __m256i js = _mm256_add_epi32(_mm256_set1_epi32(j), lane);
            const __mmask8 m =
                _mm512_cmp_pd_mask(r2, lim, _CMP_LT_OQ)
              & _mm256_cmpneq_epi32_mask(js, self)
              & __mmask8((1u << n) - 1);

            // Compressed in registers: the memory form is slow on some
            // processors
            _mm512_storeu_pd(nr2 + k, _mm512_maskz_compress_pd(m, r2));
            _mm256_storeu_si256
            (
                reinterpret_cast<__m256i*>(nb + k),
                _mm256_maskz_compress_epi32(m, js)
            );
            k += _mm_popcnt_u32(m);
        }
    }
    return k;
}


namespace
{
// The compression of four lanes selected by the 4-bit mask m: the indices
// of the selected lanes in order, then as int32 pairs for a double permute
struct compressTable
{
    int lanes[16][4];
    int pairs[16][8];
    compressTable()
    {
        for (int m = 0; m < 16; ++m)
        {
            int n = 0;
            for (int l = 0; l < 4; ++l)
            {
                if (m & (1 << l))
                {
                    lanes[m][n] = l;
                    pairs[m][2*n] = 2*l;
                    pairs[m][2*n + 1] = 2*l + 1;
                    ++n;
                }
            }
            for (; n < 4; ++n)
            {
                lanes[m][n] = 0;
                pairs[m][2*n] = 0;
                pairs[m][2*n + 1] = 1;
            }
        }
    }
};
const compressTable compress4;
}


__attribute__((target("avx2,popcnt")))
Foam::label Foam::candidateFilter::avx2
(
    const vector& p,
    const label i,
    const vector* __restrict__ x,
    const label* rBegin,
    const label* rEnd,
    const label nRanges,
    const scalar r2Max,
    label* __restrict__ nb,
    scalar* __restrict__ nr2
)
{
    const __m256d xi = _mm256_set1_pd(p.x());
    const __m256d yi = _mm256_set1_pd(p.y());
    const __m256d zi = _mm256_set1_pd(p.z());
    const __m256d lim = _mm256_set1_pd(r2Max);

    label k = 0;
    for (label r = 0; r < nRanges; ++r)
    {
        const label jEnd = rEnd[r];
        for (label j = rBegin[r]; j < jEnd; j += 4)
        {
            const label n = jEnd - j < 4 ? jEnd - j : 4;
            const double* s = &x[j].x();

            // Four stored points are A = x0 y0 z0 x1, B = y1 z1 x2 y2,
            // C = z2 x3 y3 z3; masked loads do not touch memory past the range
            __m256d A, B, C;
            if (n == 4)
            {
                A = _mm256_loadu_pd(s);
                B = _mm256_loadu_pd(s + 4);
                C = _mm256_loadu_pd(s + 8);
            }
            else
            {
                const int d = 3*n;
                const __m256i lane = _mm256_setr_epi64x(0, 1, 2, 3);
                A = _mm256_maskload_pd
                (
                    s, _mm256_cmpgt_epi64(_mm256_set1_epi64x(d), lane)
                );
                B = _mm256_maskload_pd
                (
                    s + 4, _mm256_cmpgt_epi64(_mm256_set1_epi64x(d - 4), lane)
                );
                C = _mm256_maskload_pd
                (
                    s + 8, _mm256_cmpgt_epi64(_mm256_set1_epi64x(d - 8), lane)
                );
            }
            // x0 x3 x2 x1, y1 y0 y3 y2, z2 z1 z0 z3, then put in order
            const __m256d X = _mm256_permute4x64_pd
            (
                _mm256_blend_pd(_mm256_blend_pd(A, B, 0x4), C, 0x2), 0x6c
            );
            const __m256d Y = _mm256_permute_pd
            (
                _mm256_blend_pd(_mm256_blend_pd(A, B, 0x9), C, 0x4), 0x5
            );
            const __m256d Z = _mm256_permute4x64_pd
            (
                _mm256_blend_pd(_mm256_blend_pd(A, B, 0x2), C, 0x9), 0xc6
            );
            const __m256d dx = _mm256_sub_pd(xi, X);
            const __m256d dy = _mm256_sub_pd(yi, Y);
            const __m256d dz = _mm256_sub_pd(zi, Z);
            const __m256d r2 = _mm256_add_pd
            (
                _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                _mm256_mul_pd(dz, dz)
            );
            unsigned m = unsigned(_mm256_movemask_pd
            (
                _mm256_cmp_pd(r2, lim, _CMP_LT_OQ)
            )) & ((1u << n) - 1);
            const unsigned self = unsigned(i - j);
            m &= self < 4u ? ~(1u << self) : ~0u;

            _mm256_storeu_pd
            (
                nr2 + k,
                _mm256_castps_pd
                (
                    _mm256_permutevar8x32_ps
                    (
                        _mm256_castpd_ps(r2),
                        _mm256_loadu_si256
                        (
                            reinterpret_cast<const __m256i*>(compress4.pairs[m])
                        )
                    )
                )
            );
            _mm_storeu_si128
            (
                reinterpret_cast<__m128i*>(nb + k),
                _mm_add_epi32
                (
                    _mm_set1_epi32(j),
                    _mm_loadu_si128
                    (
                        reinterpret_cast<const __m128i*>(compress4.lanes[m])
                    )
                )
            );
            k += _mm_popcnt_u32(m);
        }
    }
    return k;
}


bool Foam::candidateFilter::avx512Available()
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
}


bool Foam::candidateFilter::avx2Available()
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
}


namespace
{
Foam::candidateFilter::function chooseFilter()
{
    using namespace Foam::candidateFilter;

    // SPH_CANDIDATE_FILTER caps the instruction set (for measurements)
    const char* env = std::getenv("SPH_CANDIDATE_FILTER");
    const std::string cap(env ? env : "");
    if (cap != "portable" && cap != "avx2" && avx512Available())
    {
        return &avx512;
    }
    if (cap != "portable" && avx2Available())
    {
        return &avx2;
    }
    return &portable;
}
}

const Foam::candidateFilter::function Foam::candidateFilter::selected =
    chooseFilter();


const bool Foam::packsInOneRegister =
    Foam::candidateFilter::selected == &Foam::candidateFilter::avx512;


const char* Foam::candidateFilter::selectedName()
{
    return selected == &avx512 ? "avx512"
        : selected == &avx2 ? "avx2" : "portable";
}
