#include "clusterAnalysis.H"
#include "cellLinkedList.H"

#include <Eigen/Dense>
#include <numeric>

namespace
{

// Union-find with path halving
Foam::label findRoot(Foam::labelList& parent, Foam::label i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

} // End anonymous namespace


Foam::label Foam::sphCluster::nDropsIn() const
{
    label n = 0;
    for (const label k : nPerDrop)
    {
        n += (k > 0);
    }
    return n;
}


Foam::clusterAnalysis::clusterAnalysis
(
    const vectorField& x,
    const vectorField& U,
    const scalarField& mass,
    const labelList& dropId,
    const label nDrops,
    const scalar linkLength,
    const scalar dx
)
:
    clusters_(),
    clusterOf_(x.size(), -1)
{
    const label n = x.size();
    if (n == 0)
    {
        return;
    }

    // Sorted copy of the positions for the cell-linked list
    cellLinkedList cll(linkLength, 1);
    labelList newToOld;
    cll.build(x, newToOld);
    vectorField xs(n);
    forAll(newToOld, k)
    {
        xs[k] = x[newToOld[k]];
    }

    labelList parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    cll.forEachNeighbourSerial
    (
        xs,
        sqr(linkLength),
        [&](const label i, const label j, const vector&, const scalar)
        {
            const label ri = findRoot(parent, i);
            const label rj = findRoot(parent, j);
            if (ri != rj)
            {
                // Smaller root wins: the result does not depend on order
                parent[max(ri, rj)] = min(ri, rj);
            }
        }
    );

    // Roots to provisional cluster ids
    labelList rootId(n, -1);
    labelList provisional(n);
    label nClusters = 0;
    for (label k = 0; k < n; ++k)
    {
        const label r = findRoot(parent, k);
        if (rootId[r] < 0)
        {
            rootId[r] = nClusters++;
        }
        provisional[newToOld[k]] = rootId[r];
    }

    List<sphCluster> cl(nClusters);
    for (sphCluster& c : cl)
    {
        c.nPerDrop = labelList(nDrops, Zero);
    }
    forAll(x, i)
    {
        sphCluster& c = cl[provisional[i]];
        ++c.nParticles;
        c.mass += mass[i];
        c.centre += mass[i]*x[i];
        c.U += mass[i]*U[i];
        if (dropId[i] >= 0 && dropId[i] < nDrops)
        {
            ++c.nPerDrop[dropId[i]];
        }
    }
    for (sphCluster& c : cl)
    {
        c.centre /= c.mass;
        c.U /= c.mass;
    }

    // Second moments about the centres
    List<symmTensor> C(nClusters, Zero);
    forAll(x, i)
    {
        const vector d(x[i] - cl[provisional[i]].centre);
        C[provisional[i]] += mass[i]*sqr(d);
    }
    forAll(cl, k)
    {
        sphCluster& c = cl[k];
        const symmTensor M(C[k]/c.mass + symmTensor(I)*sqr(dx)/12);

        Eigen::Matrix3d A;
        A << M.xx(), M.xy(), M.xz(),
             M.xy(), M.yy(), M.yz(),
             M.xz(), M.yz(), M.zz();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
        const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
        const Eigen::Matrix3d V = eig.eigenvectors();
        for (direction d = 0; d < 3; ++d)
        {
            const label col = 2 - d;
            c.semiAxes[d] = Foam::sqrt(5*max(lambda(col), 0.0));
            c.axes.row(d, vector(V(0, col), V(1, col), V(2, col)));
        }
    }

    // Largest mass first; ties keep the order of appearance
    labelList order(nClusters);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&](label a, label b){ return cl[a].mass > cl[b].mass; }
    );
    labelList newIndex(nClusters);
    clusters_.setSize(nClusters);
    forAll(order, k)
    {
        clusters_[k] = cl[order[k]];
        newIndex[order[k]] = k;
    }
    forAll(clusterOf_, i)
    {
        clusterOf_[i] = newIndex[provisional[i]];
    }
}
