#include "sphDecomposition.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "ListOps.H"

Foam::sphDecomposition::sphDecomposition(const polyMesh& mesh)
:
    mesh_(mesh),
    domain_(mesh.points(), true),
    procBounds_(Pstream::nProcs()),
    boxes_(true)
{
    procBounds_[Pstream::myProcNo()] = boundBox(mesh.points(), false);
    Pstream::gatherList(procBounds_);
    Pstream::scatterList(procBounds_);

    // The cells fill the box when their volumes add up to its volume
    const boundBox& bb = procBounds_[Pstream::myProcNo()];
    const scalar Vbox = bb.volume();
    const scalar Vcells = sum(mesh.cellVolumes());
    boxes_ = returnReduce(mag(Vcells - Vbox) <= 1e-9*Vbox, andOp<bool>());
}


bool Foam::sphDecomposition::inBox(const boundBox& bb, const point& p) const
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        // Closed at the global upper bound, open at a shared upper face
        const bool atTop = bb.max()[d] >= domain_.max()[d];
        if
        (
            p[d] < bb.min()[d]
         || p[d] > bb.max()[d]
         || (!atTop && p[d] == bb.max()[d])
        )
        {
            return false;
        }
    }
    return true;
}


bool Foam::sphDecomposition::owns(const point& p) const
{
    return
        boxes_
      ? inBox(procBounds_[Pstream::myProcNo()], p)
      : mesh_.findCell(p) >= 0;
}


Foam::List<Foam::sphParticles> Foam::sphDecomposition::sendReceive
(
    const sphParticles& cloud,
    const List<DynamicList<label>>& idx
)
{
    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    forAll(idx, q)
    {
        if (q != Pstream::myProcNo())
        {
            UOPstream os(q, bufs);
            cloud.subset(idx[q]).write(os);
        }
    }
    bufs.finishedSends();
    List<sphParticles> received(Pstream::nProcs());
    forAll(received, q)
    {
        if (q != Pstream::myProcNo())
        {
            UIPstream is(q, bufs);
            received[q].read(is);
        }
    }
    return received;
}


void Foam::sphDecomposition::distribute(sphParticles& cloud) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    // Every processor holds the same set: the lowest claimant keeps each
    labelList claim(cloud.size(), labelMax);
    forAll(cloud.x, i)
    {
        if (owns(cloud.x[i]))
        {
            claim[i] = Pstream::myProcNo();
        }
    }
    Pstream::listCombineGather(claim, minEqOp<label>());
    Pstream::listCombineScatter(claim);
    boolList mine(cloud.size());
    label nOrphans = 0;
    forAll(claim, i)
    {
        mine[i] = (claim[i] == Pstream::myProcNo());
        // Outside every processor's cells but inside the bounds: the
        // master keeps it, and the first neighbour search removes it
        if (claim[i] == labelMax)
        {
            mine[i] = Pstream::master();
            ++nOrphans;
        }
    }
    cloud.keep(mine);
    cloud.procId = Pstream::myProcNo();
    if (nOrphans)
    {
        Info<< nOrphans << " particles in no processor's cells" << endl;
    }
    report(cloud);
}


void Foam::sphDecomposition::exchange
(
    sphParticles& cloud,
    const scalar haloWidth
) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    const label me = Pstream::myProcNo();
    const label nBefore = returnReduce(cloud.size(), sumOp<label>());

    // Migration: a particle that left this processor's cells goes to the
    // processors whose box holds it (one, for boxes); one that left the
    // mesh bounds stays, for its owner's neighbour search to remove
    List<DynamicList<label>> idx(Pstream::nProcs());
    boolList stay(cloud.size(), true);
    forAll(cloud.x, i)
    {
        const point& p = cloud.x[i];
        if (!domain_.contains(p) || owns(p))
        {
            continue;
        }
        forAll(procBounds_, q)
        {
            if
            (
                q != me
             && (boxes_ ? inBox(procBounds_[q], p) : procBounds_[q].contains(p))
            )
            {
                idx[q].append(i);
                stay[i] = false;
            }
        }
    }
    List<sphParticles> in(sendReceive(cloud, idx));
    cloud.keep(stay);
    forAll(in, q)
    {
        if (q == me) continue;
        if (!boxes_)
        {
            boolList mine(in[q].size());
            forAll(mine, i)
            {
                mine[i] = owns(in[q].x[i]);
            }
            in[q].keep(mine);
        }
        in[q].procId = me;
        cloud.append(in[q]);
    }
    const label nAfter = returnReduce(cloud.size(), sumOp<label>());
    if (nAfter != nBefore)
    {
        FatalErrorInFunction
            << "The exchange between processors holds " << nAfter
            << " particles of " << nBefore << ": a particle on a face"
            << " between processors was lost or doubled" << exit(FatalError);
    }

    // Halo: copies of the owned particles within haloWidth of another
    // processor's box
    forAll(idx, q)
    {
        idx[q].clear();
        if (q == me) continue;
        boundBox bb(procBounds_[q]);
        bb.min() -= vector::uniform(haloWidth);
        bb.max() += vector::uniform(haloWidth);
        forAll(cloud.x, i)
        {
            if (domain_.contains(cloud.x[i]) && bb.contains(cloud.x[i]))
            {
                idx[q].append(i);
            }
        }
    }
    in = sendReceive(cloud, idx);
    forAll(in, q)
    {
        if (q != me)
        {
            cloud.append(in[q]);
        }
    }
}


Foam::sphParticles Foam::sphDecomposition::gatherLocal
(
    sphParticles&& local
) const
{
    sphParticles all;
    if (Pstream::master())
    {
        all = std::move(local);
    }
    if (Pstream::parRun())
    {
        PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
        if (!Pstream::master())
        {
            UOPstream os(Pstream::masterNo(), bufs);
            local.write(os);
        }
        bufs.finishedSends();
        if (Pstream::master())
        {
            for (label q = 1; q < Pstream::nProcs(); ++q)
            {
                UIPstream is(q, bufs);
                sphParticles part;
                part.read(is);
                all.append(part);
            }
        }
    }
    // In the order of creation, the same for any decomposition (and from
    // one write to the next)
    labelList order;
    sortedOrder(all.origId, order);
    all.reorder(order);
    return all;
}


Foam::sphParticles Foam::sphDecomposition::gather
(
    const sphParticles& cloud
) const
{
    return gatherLocal(sphParticles(cloud));
}


Foam::sphParticles Foam::sphDecomposition::gather
(
    const sphParticles& cloud,
    const scalarField& p
) const
{
    sphParticles local(cloud);
    local.p = p;
    return gatherLocal(std::move(local));
}


Foam::labelList Foam::sphDecomposition::nPerProcessor
(
    const sphParticles& cloud
) const
{
    labelList n(Pstream::nProcs(), Zero);
    forAll(cloud.procId, i)
    {
        if (cloud.procId[i] == Pstream::myProcNo())
        {
            ++n[Pstream::myProcNo()];
        }
    }
    Pstream::gatherList(n);
    Pstream::scatterList(n);
    return n;
}


void Foam::sphDecomposition::report(const sphParticles& cloud) const
{
    if (!Pstream::parRun())
    {
        return;
    }
    const labelList n(nPerProcessor(cloud));
    Info<< "Particles per processor:";
    for (const label ni : n)
    {
        Info<< ' ' << ni;
    }
    Info<< " (largest/mean "
        << scalar(max(n))*n.size()/max(sum(n), label(1)) << ")" << nl << endl;
}
