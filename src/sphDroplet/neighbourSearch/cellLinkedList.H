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
    on the thread count. gatherPacks() hands a particle's neighbours over
    in packs of 8 (scalarPack.H), for loops that sum 8 pairs at once.

SourceFiles
    cellLinkedList.C
    cellLinkedListI.H

\*---------------------------------------------------------------------------*/

#ifndef cellLinkedList_H
#define cellLinkedList_H

#include "vectorField.H"
#include "labelList.H"
#include "point.H"
#include "candidateFilter.H"
#include "scalarPack.H"
#include <vector>
#include <type_traits>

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

        //- The same with the neighbours in packs of 8 (scalarPack.H):
        //  acc.addPack(pack) for each 8 neighbours j, the last pack padded
        template<class Gather>
        void gatherPacks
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

        //- The gather compiled for the processor of the candidate filter
        template<bool Packs, class Gather>
        void dispatch
        (
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- gather() on all threads, compiled for the baseline processor
        template<bool Packs, class Gather>
        void gatherRows
        (
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- The same compiled for AVX-512, where the candidate filter is
        //  (the same operations, but 32 registers hold a particle's sums)
        template<bool Packs, class Gather>
        SPH_TARGET_AVX512 void gatherRowsAvx512
        (
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- Gather for the particles of cell (ix, iy, iz), inlined into
        //  each gather so that it is compiled for that gather's processor
        template<bool Packs, class Gather>
        inline __attribute__((always_inline)) void visitCell
        (
            const label ix,
            const label iy,
            const label iz,
            const vectorField& x,
            const scalar r2Max,
            const Gather& g
        ) const;

        //- The neighbours 0..k-1 to acc.add one by one, or (true_type)
        //  in packs to acc.addPack (the buffers hold 8 entries more)
        template<class Accumulator>
        static inline __attribute__((always_inline)) void addNeighbours
        (
            Accumulator& acc,
            const vector* __restrict__ xp,
            const label i,
            const label k,
            label* __restrict__ nb,
            scalar* __restrict__ nr2,
            std::false_type
        );

        template<class Accumulator>
        static inline __attribute__((always_inline)) void addNeighbours
        (
            Accumulator& acc,
            const vector* __restrict__ xp,
            const label i,
            const label k,
            label* __restrict__ nb,
            scalar* __restrict__ nr2,
            std::true_type
        );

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


#include "cellLinkedListI.H"

#endif
