/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::cellLinkedList

Description
    O(N) neighbour search: a uniform grid of cells of 1/reach of the kernel
    support over the particles' bounding box (reach 2 measured faster than
    1: the (2 reach + 1)^3 cells searched hold 42% fewer candidates). build() bins the particles and
    returns the permutation that sorts them by cell (a stable counting sort);
    once the cloud is reordered with it, each cell's particles are one
    contiguous range, and forEachNeighbour() visits, for every particle i,
    every j != i within the support, from the surrounding cells.

    The visit is a gather: the operator writes to particle i only, so the
    loop runs on all threads without races, and its result does not depend
    on the thread count.

SourceFiles
    cellLinkedList.C

\*---------------------------------------------------------------------------*/

#ifndef cellLinkedList_H
#define cellLinkedList_H

#include "vectorField.H"
#include "labelList.H"
#include "point.H"
#include "candidateFilter.H"
#include <vector>

namespace Foam
{

class cellLinkedList
{
    // Private data

        //- Cell edge length (>= support radius/reach)
        scalar cellSize_;

        //- Cells searched on each side
        label reach_;

        //- Grid cells: those of the fixed grid of cellSize from the origin,
        //  from (ix0, iy0, iz0) on, and the counts
        label ix0_, iy0_, iz0_;
        label nx_, ny_, nz_;

        //- Start of each cell's range in the sorted cloud (size nCells+1)
        labelList cellStart_;

        //- Largest number of (dy, dz) rows searched
        static const label maxRanges_ = 49;


public:

    // Constructors

        //- Construct for neighbours within rSupport
        explicit cellLinkedList(const scalar rSupport, const label reach = 2);


    // Member functions

        //- Bin the positions; newToOld sorts the cloud by cell
        void build(const vectorField& x, labelList& newToOld);

        //- The same, and within a cell by key (unique): the order then
        //  depends on the particles, not on the cloud's order, so that the
        //  processors of a parallel run sum each particle's neighbours in
        //  the serial run's order
        void build
        (
            const vectorField& x,
            const labelUList& key,
            labelList& newToOld
        );

        //- Number of cells
        label nCells() const
        {
            return nx_*ny_*nz_;
        }

        //- Cell edge length
        scalar cellSize() const
        {
            return cellSize_;
        }

        //- Gather over neighbours, the form of the hot loops: for each
        //  particle i, acc = g.begin(i); acc.add(j, x_i - x_j, r2) for each
        //  j != i with r2 < r2Max; g.end(i, acc). The accumulator is a
        //  local object, so the compiler keeps the sums in registers.
        template<class Gather>
        void gather
        (
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- The same, in one thread
        template<class Gather>
        void gatherSerial
        (
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- For each particle i and each j != i with |x_i - x_j|^2 < r2Max,
        //  call op(i, j, x_i - x_j, r2). The cloud must be sorted by build().
        //  op writes to particle i only.
        template<class Op>
        void forEachNeighbour
        (
            const vectorField& x,
            const scalar r2Max,
            const Op& op
        ) const;

        //- The same, in one thread (for callers that are not thread-safe)
        template<class Op>
        void forEachNeighbourSerial
        (
            const vectorField& x,
            const scalar r2Max,
            const Op& op
        ) const;


private:

        //- gather() on all threads, compiled for the baseline processor
        template<class Gather>
        void gatherRows
        (
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- The same compiled for AVX-512, where the candidate filter is
        //  (the same operations, but 32 registers hold a particle's sums)
        template<class Gather>
        SPH_TARGET_AVX512 void gatherRowsAvx512
        (
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- Gather for the particles of cell (ix, iy, iz), inlined into
        //  each gather so that it is compiled for that gather's processor
        template<class Gather>
        inline __attribute__((always_inline)) void visitCell
        (
            const label ix,
            const label iy,
            const label iz,
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- Adapter of a pair operator to a gather
        template<class Op>
        struct pairGather
        {
            const Op& op;

            struct accumulator
            {
                const Op& op;
                const label i;

                inline void add(const label j, const vector& rij, scalar r2)
                {
                    op(i, j, rij, r2);
                }
            };

            accumulator begin(const label i) const
            {
                return accumulator{op, i};
            }

            void end(const label, const accumulator&) const
            {}
        };
};

} // End namespace Foam


// * * * * * * * * * * * * * * * Template functions * * * * * * * * * * * * * //

template<class Gather>
inline void Foam::cellLinkedList::visitCell
(
    const label ix,
    const label iy,
    const label iz,
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    const label c = ix + nx_*(iy + ny_*iz);
    const label iBegin = cellStart_[c];
    const label iEnd = cellStart_[c+1];
    if (iBegin == iEnd)
    {
        return;
    }

    // Contiguous particle ranges of the surrounding cells
    label rBegin[maxRanges_], rEnd[maxRanges_];
    label nRanges = 0;
    for (label dz = -reach_; dz <= reach_; ++dz)
    {
        const label kz = iz + dz;
        if (kz < 0 || kz >= nz_) continue;
        for (label dy = -reach_; dy <= reach_; ++dy)
        {
            const label ky = iy + dy;
            if (ky < 0 || ky >= ny_) continue;

            // Cells dx = -reach..reach are adjacent in memory: one range
            const label kx0 = max(ix - reach_, label(0));
            const label kx1 = min(ix + reach_, nx_ - 1);
            const label c0 = kx0 + nx_*(ky + ny_*kz);
            const label c1 = kx1 + nx_*(ky + ny_*kz);
            if (cellStart_[c0] < cellStart_[c1+1])
            {
                rBegin[nRanges] = cellStart_[c0];
                rEnd[nRanges] = cellStart_[c1+1];
                ++nRanges;
            }
        }
    }

    label nCandidates = 0;
    for (label r = 0; r < nRanges; ++r)
    {
        nCandidates += rEnd[r] - rBegin[r];
    }

    // Per-thread buffers of the neighbours of one particle (the filter may
    // write 8 entries past the last)
    thread_local std::vector<label> nbr;
    thread_local std::vector<scalar> nbrR2;
    if (label(nbr.size()) < nCandidates + 8)
    {
        nbr.resize(2*nCandidates + 8);
        nbrR2.resize(2*nCandidates + 8);
    }
    label* __restrict__ nb = nbr.data();
    scalar* __restrict__ nr2 = nbrR2.data();

    const vector* __restrict__ xp = x.cdata();

    for (label i = iBegin; i < iEnd; ++i)
    {
        const scalar xi = xp[i].x(), yi = xp[i].y(), zi = xp[i].z();
        const label k = candidateFilter::selected
        (
            xp[i], i, xp, rBegin, rEnd, nRanges, r2Max, nb, nr2
        );

        auto acc = g.begin(i);
        for (label n = 0; n < k; ++n)
        {
            const label j = nb[n];
            acc.add(j, vector(xi - xp[j].x(), yi - xp[j].y(), zi - xp[j].z()), nr2[n]);
        }
        g.end(i, acc);
    }
}


template<class Gather>
void Foam::cellLinkedList::gather
(
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    if (candidateFilter::selected == &candidateFilter::avx512)
    {
        gatherRowsAvx512(x, r2Max, g);
    }
    else
    {
        gatherRows(x, r2Max, g);
    }
}


// The rows of cells (iy, iz), x rows whole, on all threads
#define SPH_GATHER_ROWS                                                       \
    const label nyz = ny_*nz_;                                                \
    _Pragma("omp parallel for schedule(dynamic, 4)")                          \
    for (label yz = 0; yz < nyz; ++yz)                                        \
    {                                                                         \
        const label iy = yz % ny_;                                            \
        const label iz = yz / ny_;                                            \
        for (label ix = 0; ix < nx_; ++ix)                                    \
        {                                                                     \
            visitCell(ix, iy, iz, x, r2Max, g);                               \
        }                                                                     \
    }

template<class Gather>
void Foam::cellLinkedList::gatherRows
(
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    SPH_GATHER_ROWS
}


template<class Gather>
SPH_TARGET_AVX512 void Foam::cellLinkedList::gatherRowsAvx512
(
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    SPH_GATHER_ROWS
}

#undef SPH_GATHER_ROWS


template<class Gather>
void Foam::cellLinkedList::gatherSerial
(
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    for (label iz = 0; iz < nz_; ++iz)
    {
        for (label iy = 0; iy < ny_; ++iy)
        {
            for (label ix = 0; ix < nx_; ++ix)
            {
                visitCell(ix, iy, iz, x, r2Max, g);
            }
        }
    }
}


template<class Op>
void Foam::cellLinkedList::forEachNeighbour
(
    const vectorField& x,
    const scalar r2Max,
    const Op& op
) const
{
    gather(x, r2Max, pairGather<Op>{op});
}


template<class Op>
void Foam::cellLinkedList::forEachNeighbourSerial
(
    const vectorField& x,
    const scalar r2Max,
    const Op& op
) const
{
    gatherSerial(x, r2Max, pairGather<Op>{op});
}

#endif
