/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::cellLinkedList

Description
    O(N) neighbour search: a uniform grid of cells the size of the kernel
    support over the particles' bounding box. build() bins the particles and
    returns the permutation that sorts them by cell (a stable counting sort);
    once the cloud is reordered with it, each cell's particles are one
    contiguous range, and forEachNeighbour() visits, for every particle i,
    every j != i within the support, from the 27 surrounding cells.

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

namespace Foam
{

class cellLinkedList
{
    // Private data

        //- Cell edge length (>= support radius)
        scalar cellSize_;

        //- Grid origin and cell counts
        point origin_;
        label nx_, ny_, nz_;

        //- Start of each cell's range in the sorted cloud (size nCells+1)
        labelList cellStart_;

        //- Cell of each particle, in sorted order
        labelList cellOf_;


public:

    // Constructors

        explicit cellLinkedList(const scalar cellSize);


    // Member functions

        //- Bin the positions; newToOld sorts the cloud by cell
        void build(const vectorField& x, labelList& newToOld);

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

        //- For each particle i and each j != i with |x_i - x_j|^2 < r2Max,
        //  call op(i, j, x_i - x_j, r2). The cloud must be sorted by build().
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

        //- Visit the neighbours of the particles of cell (ix, iy, iz)
        template<class Op>
        inline void visitCell
        (
            const label ix,
            const label iy,
            const label iz,
            const vectorField& x,
            const scalar r2Max,
            const Op& op
        ) const;
};

} // End namespace Foam


// * * * * * * * * * * * * * * * Template functions * * * * * * * * * * * * * //

template<class Op>
inline void Foam::cellLinkedList::visitCell
(
    const label ix,
    const label iy,
    const label iz,
    const vectorField& x,
    const scalar r2Max,
    const Op& op
) const
{
    const label c = ix + nx_*(iy + ny_*iz);
    const label iBegin = cellStart_[c];
    const label iEnd = cellStart_[c+1];
    if (iBegin == iEnd)
    {
        return;
    }

    // Contiguous particle ranges of the (up to 27) surrounding cells
    label rBegin[27], rEnd[27];
    label nRanges = 0;
    for (label dz = -1; dz <= 1; ++dz)
    {
        const label kz = iz + dz;
        if (kz < 0 || kz >= nz_) continue;
        for (label dy = -1; dy <= 1; ++dy)
        {
            const label ky = iy + dy;
            if (ky < 0 || ky >= ny_) continue;

            // Cells dx = -1..1 are adjacent in memory: one range
            const label kx0 = max(ix - 1, label(0));
            const label kx1 = min(ix + 1, nx_ - 1);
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

    for (label i = iBegin; i < iEnd; ++i)
    {
        const vector& xi = x[i];
        for (label r = 0; r < nRanges; ++r)
        {
            for (label j = rBegin[r]; j < rEnd[r]; ++j)
            {
                const vector rij(xi - x[j]);
                const scalar r2 = magSqr(rij);
                if (r2 < r2Max && j != i)
                {
                    op(i, j, rij, r2);
                }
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
    const label nyz = ny_*nz_;

    #pragma omp parallel for schedule(dynamic, 16)
    for (label yz = 0; yz < nyz; ++yz)
    {
        const label iy = yz % ny_;
        const label iz = yz / ny_;
        for (label ix = 0; ix < nx_; ++ix)
        {
            visitCell(ix, iy, iz, x, r2Max, op);
        }
    }
}


template<class Op>
void Foam::cellLinkedList::forEachNeighbourSerial
(
    const vectorField& x,
    const scalar r2Max,
    const Op& op
) const
{
    for (label iz = 0; iz < nz_; ++iz)
    {
        for (label iy = 0; iy < ny_; ++iy)
        {
            for (label ix = 0; ix < nx_; ++ix)
            {
                visitCell(ix, iy, iz, x, r2Max, op);
            }
        }
    }
}

#endif
