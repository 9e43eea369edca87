/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::clusterAnalysis

Description
    Connected clusters of particles: two particles are linked when closer
    than the linking length (the kernel support), and a cluster is a set of
    particles connected by links (union-find over the cell-linked list).

    For each cluster: particle count, mass, centre of mass, velocity, the
    particles of each drop, and the principal semi-axes of the equivalent
    uniform ellipsoid from the second-moment (inertia) tensor, solved with
    Eigen: a solid ellipsoid of semi-axis a has second moment a^2/5 along
    it. Each particle is counted as a cube of side dx (adding dx^2/12), so
    that a lattice sphere gives its radius.

    Clusters are sorted by mass, largest first.

SourceFiles
    clusterAnalysis.C

\*---------------------------------------------------------------------------*/

#ifndef clusterAnalysis_H
#define clusterAnalysis_H

#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"
#include "tensor.H"
#include "point.H"

namespace Foam
{

//- One connected cluster of particles
struct sphCluster
{
    label nParticles = 0;
    scalar mass = 0;
    point centre = Zero;
    vector U = Zero;

    //- Principal semi-axes, largest first, and their directions (rows)
    vector semiAxes = Zero;
    tensor axes = Zero;

    //- Particles of each initial drop
    labelList nPerDrop;

    //- Number of drops with particles in the cluster
    label nDropsIn() const;
};


class clusterAnalysis
{
    //- Clusters, largest mass first
    List<sphCluster> clusters_;

    //- Cluster of each particle (index into clusters_)
    labelList clusterOf_;

public:

    //- Analyse the particles; dropId in [0, nDrops)
    clusterAnalysis
    (
        const vectorField& x,
        const vectorField& U,
        const scalarField& mass,
        const labelList& dropId,
        const label nDrops,
        const scalar linkLength,
        const scalar dx
    );

    const List<sphCluster>& clusters() const
    {
        return clusters_;
    }

    const labelList& clusterOf() const
    {
        return clusterOf_;
    }
};

} // End namespace Foam

#endif
