#include "cellLinkedList.H"
#include "boundBox.H"
#include "error.H"

Foam::cellLinkedList::cellLinkedList(const scalar rSupport, const label reach)
:
    cellSize_(rSupport/reach),
    reach_(reach),
    ix0_(0),
    iy0_(0),
    iz0_(0),
    nx_(1),
    ny_(1),
    nz_(1),
    cellStart_(2, Zero)
{
    if (!(cellSize_ > 0) || reach_ < 1 || (2*reach_ + 1)*(2*reach_ + 1) > maxRanges_)
    {
        FatalErrorInFunction
            << "Support radius must be positive and reach in [1, 3]: "
            << rSupport << ", " << reach_
            << exit(FatalError);
    }
}


void Foam::cellLinkedList::build(const vectorField& x, labelList& newToOld)
{
    const label nParticles = x.size();

    if (nParticles == 0)
    {
        nx_ = ny_ = nz_ = 1;
        cellStart_ = labelList(2, Zero);
        newToOld.clear();
        return;
    }

    // Cells of a grid fixed in space, so that a particle's cell does not
    // depend on the other particles (a processor bins as the serial run)
    const scalar inv = 1.0/cellSize_;
    auto gridCell = [inv](const scalar xi)
    {
        return label(std::floor(xi*inv));
    };
    boundBox bb(x, false);
    ix0_ = gridCell(bb.min().x());
    iy0_ = gridCell(bb.min().y());
    iz0_ = gridCell(bb.min().z());
    nx_ = gridCell(bb.max().x()) - ix0_ + 1;
    ny_ = gridCell(bb.max().y()) - iy0_ + 1;
    nz_ = gridCell(bb.max().z()) - iz0_ + 1;

    const double nCellsD = double(nx_)*double(ny_)*double(nz_);
    if (nCellsD > 2.0e8)
    {
        FatalErrorInFunction
            << "The particles span " << bb.span() << " m: " << nCellsD
            << " search cells of " << cellSize_ << " m are too many."
            << " Shrink the mesh so that strays are removed sooner."
            << exit(FatalError);
    }

    const label nc = nCells();

    // Cell of each particle
    labelList cellOfOld(nParticles);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nParticles; ++i)
    {
        const label ix = gridCell(x[i].x()) - ix0_;
        const label iy = gridCell(x[i].y()) - iy0_;
        const label iz = gridCell(x[i].z()) - iz0_;
        cellOfOld[i] = ix + nx_*(iy + ny_*iz);
    }

    // Stable counting sort by cell
    cellStart_.setSize(nc + 1);
    cellStart_ = 0;
    forAll(cellOfOld, i)
    {
        ++cellStart_[cellOfOld[i] + 1];
    }
    for (label c = 0; c < nc; ++c)
    {
        cellStart_[c+1] += cellStart_[c];
    }

    labelList fill(SubList<label>(cellStart_, nc));
    newToOld.setSize(nParticles);
    forAll(cellOfOld, i)
    {
        const label k = fill[cellOfOld[i]]++;
        newToOld[k] = i;
    }
}


void Foam::cellLinkedList::build
(
    const vectorField& x,
    const labelUList& key,
    labelList& newToOld
)
{
    build(x, newToOld);

    // Insertion sort within each cell: the cells are short, and from one
    // step to the next mostly in order already; each cell is sorted on its
    // own, so the order is the same on any thread count
    const label nc = nCells();
    #pragma omp parallel for schedule(static)
    for (label c = 0; c < nc; ++c)
    {
        for (label k = cellStart_[c] + 1; k < cellStart_[c+1]; ++k)
        {
            const label moving = newToOld[k];
            label m = k;
            while (m > cellStart_[c] && key[newToOld[m-1]] > key[moving])
            {
                newToOld[m] = newToOld[m-1];
                --m;
            }
            newToOld[m] = moving;
        }
    }
}
