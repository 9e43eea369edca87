/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Namespace
    Foam::candidateFilter

Description
    The first half of every neighbour loop: of the candidates j in the
    contiguous ranges [rBegin[r], rEnd[r]) of the surrounding cells, those
    with j != i and |x_i - x_j|^2 < r2Max, in order, with their r2.

    Three implementations that select the same candidates in the same order
    with the same r2, bit for bit: a portable one, one with AVX-512 (eight
    candidates at a time, the positions loaded as stored and compressed in
    registers) and one with AVX2 (four at a time, compressed by a table),
    the widest the processor has, chosen once when the library loads.
    With AVX-512, cellLinkedList's gathers are compiled for it as well
    (with AVX2 they stay on the baseline: measured faster, README).
    SPH_CANDIDATE_FILTER=portable or avx2 in the environment caps the
    choice (for measurements).

SourceFiles
    candidateFilter.C

\*---------------------------------------------------------------------------*/

#ifndef candidateFilter_H
#define candidateFilter_H

#include "vector.H"
#include "label.H"

// Compiles a function for AVX-512 F and VL. The project compiles with
// -ffp-contract=off (etc/bashrc), so that such a function's arithmetic is
// the baseline's, bit for bit: no fused multiply-adds
#if defined(__x86_64__) && defined(__GNUC__)
#define SPH_TARGET_AVX512 __attribute__((target("avx512f,avx512vl")))
#else
#define SPH_TARGET_AVX512
#endif

namespace Foam
{
namespace candidateFilter
{

//- Each writes the selected candidates' indices to nb and their r2 to nr2
//  and returns their number; nb and nr2 hold at least 8 more entries than
//  there are candidates
label portable
(
    const vector& xi,
    const label i,
    const vector* __restrict__ x,
    const label* rBegin,
    const label* rEnd,
    const label nRanges,
    const scalar r2Max,
    label* __restrict__ nb,
    scalar* __restrict__ nr2
);

//- Only where avx512Available()
label avx512
(
    const vector& xi,
    const label i,
    const vector* __restrict__ x,
    const label* rBegin,
    const label* rEnd,
    const label nRanges,
    const scalar r2Max,
    label* __restrict__ nb,
    scalar* __restrict__ nr2
);

//- Only where avx2Available(): four candidates at a time
label avx2
(
    const vector& xi,
    const label i,
    const vector* __restrict__ x,
    const label* rBegin,
    const label* rEnd,
    const label nRanges,
    const scalar r2Max,
    label* __restrict__ nb,
    scalar* __restrict__ nr2
);

bool avx512Available();

bool avx2Available();

typedef decltype(&portable) function;

//- The implementation in use
extern const function selected;

//- Its name: "avx512", "avx2" or "portable"
const char* selectedName();

} // End namespace candidateFilter
} // End namespace Foam

#endif
