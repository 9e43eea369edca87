// r2 must be the portable loop's product and sums, not a fused multiply-add
#pragma GCC optimize("fp-contract=off")

#include "candidateFilter.H"
#include <cstdlib>
#include <cstring>
#include <immintrin.h>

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
    static_assert(sizeof(vector) == 3*sizeof(double), "packed vectors");
    static_assert(sizeof(label) == 4, "32-bit labels");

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


bool Foam::candidateFilter::avx512Available()
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
}


namespace
{
Foam::candidateFilter::function chooseFilter()
{
    const char* env = std::getenv("SPH_CANDIDATE_FILTER");
    const bool portableOnly = env && std::strcmp(env, "portable") == 0;
    return !portableOnly && Foam::candidateFilter::avx512Available()
        ? &Foam::candidateFilter::avx512 : &Foam::candidateFilter::portable;
}
}

const Foam::candidateFilter::function Foam::candidateFilter::selected =
    chooseFilter();


const char* Foam::candidateFilter::selectedName()
{
    return selected == &avx512 ? "avx512" : "portable";
}
