/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphCloudObject

Description
    Registers the SPH system on the mesh's object registry under the cloud's
    name, so that function objects listed in controlDict find it with
    mesh.lookupObject<sphCloudObject>("sphCloud"), with the drops, the
    collision parameters and the cluster analysis of the current step
    (computed once per step for all function objects). It writes nothing.

    The function objects analyse the cloud of all processors, gathered on
    the master in the order of creation (sphDecomposition::gather), so
    that a parallel run's analysis is the serial run's: every processor
    calls gather() (once a step, collectively), and only the master, for
    which it returns true, goes on with cloud(), pressure() and
    clusters().

\*---------------------------------------------------------------------------*/

#ifndef sphCloudObject_H
#define sphCloudObject_H

#include "regIOobject.H"
#include "sphSystem.H"
#include "dropletSet.H"
#include "clusterAnalysis.H"
#include "collisionParameters.H"
#include "sphDecomposition.H"

namespace Foam
{

class sphCloudObject
:
    public regIOobject
{
    const sphSystem& system_;
    const dropletSet& drops_;
    const sphDecomposition& decomposition_;
    const collisionParameters params_;

    //- The gathered cloud (with its pressure in p)
    mutable sphParticles gathered_;
    mutable label gatheredStep_;

    //- Cluster analysis of the current step, shared by function objects
    mutable autoPtr<clusterAnalysis> clusters_;
    mutable label clusterStep_;
    mutable label clusterSize_;

public:

    TypeName("sphCloudObject");

    sphCloudObject
    (
        const IOobject& io,
        const sphSystem& system,
        const dropletSet& drops,
        const sphDecomposition& decomposition
    )
    :
        regIOobject(io),
        system_(system),
        drops_(drops),
        decomposition_(decomposition),
        params_(drops, system.eos().rho0()),
        gathered_(),
        gatheredStep_(-1),
        clusters_(),
        clusterStep_(-1),
        clusterSize_(-1)
    {}

    const sphSystem& system() const
    {
        return system_;
    }

    const dropletSet& drops() const
    {
        return drops_;
    }

    const collisionParameters& parameters() const
    {
        return params_;
    }

    //- Clusters of the current particles, linked within the kernel support
    //- Gather the cloud on the master (a parallel run; every processor
    //  calls it); true where the analysis goes on
    bool gather() const;

    //- The cloud of all processors
    const sphParticles& cloud() const;

    //- Its pressure (that of sphSystem::pressure)
    tmp<scalarField> pressure() const;

    const clusterAnalysis& clusters() const;

    virtual bool writeData(Ostream&) const
    {
        return true;
    }
};

} // End namespace Foam

#endif
