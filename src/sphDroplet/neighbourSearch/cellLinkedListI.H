// The gathers of Foam::cellLinkedList: template functions

template<bool Packs, class Gather>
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
    // write 8 entries past the last, and packs read up to 8 past it)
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
        const label k = candidateFilter::selected
        (
            xp[i], i, xp, rBegin, rEnd, nRanges, r2Max, nb, nr2
        );

        auto acc = g.begin(i);
        addNeighbours
        (
            acc, xp, i, k, nb, nr2, std::integral_constant<bool, Packs>()
        );
        g.end(i, acc);
    }
}


template<class Accumulator>
inline void Foam::cellLinkedList::addNeighbours
(
    Accumulator& acc,
    const vector* __restrict__ xp,
    const label i,
    const label k,
    label* __restrict__ nb,
    scalar* __restrict__ nr2,
    std::false_type
)
{
    const scalar xi = xp[i].x(), yi = xp[i].y(), zi = xp[i].z();
    for (label n = 0; n < k; ++n)
    {
        const label j = nb[n];
        acc.add
        (
            j, vector(xi - xp[j].x(), yi - xp[j].y(), zi - xp[j].z()), nr2[n]
        );
    }
}


template<class Accumulator>
inline void Foam::cellLinkedList::addNeighbours
(
    Accumulator& acc,
    const vector* __restrict__ xp,
    const label i,
    const label k,
    label* __restrict__ nb,
    scalar* __restrict__ nr2,
    std::true_type
)
{
    if (k == 0)
    {
        return;
    }
    // The last pack's empty lanes repeat the first neighbour
    for (label l = k; l < k + packWidth; ++l)
    {
        nb[l] = nb[0];
        nr2[l] = nr2[0];
    }
    const scalar xi = xp[i].x(), yi = xp[i].y(), zi = xp[i].z();
    pairPack p;
    for (label n0 = 0; n0 < k; n0 += packWidth)
    {
        __builtin_memcpy(&p.r2, nr2 + n0, sizeof(scalarPack));
        __builtin_memcpy(p.j, nb + n0, sizeof(p.j));
        scalarPack xj = {}, yj = {}, zj = {};
        for (int l = 0; l < packWidth; ++l)
        {
            const vector& xpj = xp[p.j[l]];
            xj[l] = xpj.x();
            yj[l] = xpj.y();
            zj[l] = xpj.z();
        }
        p.rx = xi - xj;
        p.ry = yi - yj;
        p.rz = zi - zj;
        p.n = min(k - n0, packWidth);
        p.valid = firstLanes(p.n);
        acc.addPack(p);
    }
}


template<bool Packs, class Gather>
void Foam::cellLinkedList::dispatch
(
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    if (candidateFilter::selected == &candidateFilter::avx512)
    {
        gatherRowsAvx512<Packs>(x, r2Max, g);
    }
    else
    {
        gatherRows<Packs>(x, r2Max, g);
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
    dispatch<false>(x, r2Max, g);
}


template<class Gather>
void Foam::cellLinkedList::gatherPacks
(
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    dispatch<true>(x, r2Max, g);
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
            visitCell<Packs>(ix, iy, iz, x, r2Max, g);                        \
        }                                                                     \
    }

template<bool Packs, class Gather>
void Foam::cellLinkedList::gatherRows
(
    const vectorField& x,
    const scalar r2Max,
    const Gather& g
) const
{
    SPH_GATHER_ROWS
}


template<bool Packs, class Gather>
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
                visitCell<false>(ix, iy, iz, x, r2Max, g);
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

