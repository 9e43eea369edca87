#include "cellLinkedList.H"
#include "boundBox.H"
#include "error.H"

Foam::cellLinkedList::cellLinkedList(const scalar rSupport, const label reach)
:
    cellSize_(rSupport/reach),
    reach_(reach),
    origin_(Zero),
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

    boundBox bb(x, false);
    origin_ = bb.min();
    const vector span(bb.span());

    nx_ = label(span.x()/cellSize_) + 1;
    ny_ = label(span.y()/cellSize_) + 1;
    nz_ = label(span.z()/cellSize_) + 1;

    const double nCellsD = double(nx_)*double(ny_)*double(nz_);
    if (nCellsD > 2.0e8)
    {
        FatalErrorInFunction
            << "The particles span " << span << " m: " << nCellsD
            << " search cells of " << cellSize_ << " m are too many."
            << " Shrink the mesh so that strays are removed sooner."
            << exit(FatalError);
    }

    const label nc = nCells();

    // Cell of each particle
    labelList cellOfOld(nParticles);
    const scalar inv = 1.0/cellSize_;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nParticles; ++i)
    {
        const vector d((x[i] - origin_)*inv);
        const label ix = min(label(d.x()), nx_ - 1);
        const label iy = min(label(d.y()), ny_ - 1);
        const label iz = min(label(d.z()), nz_ - 1);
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
