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

\*---------------------------------------------------------------------------*/

#ifndef sphCloudObject_H
#define sphCloudObject_H

#include "regIOobject.H"
#include "sphSystem.H"
#include "dropletSet.H"
#include "clusterAnalysis.H"
#include "collisionParameters.H"

namespace Foam
{

class sphCloudObject
:
    public regIOobject
{
    const sphSystem& system_;
    const dropletSet& drops_;
    const collisionParameters params_;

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
        const dropletSet& drops
    )
    :
        regIOobject(io),
        system_(system),
        drops_(drops),
        params_(drops, system.eos().rho0()),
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
    const clusterAnalysis& clusters() const;

    virtual bool writeData(Ostream&) const
    {
        return true;
    }
};

} // End namespace Foam

#endif
