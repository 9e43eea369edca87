/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphDecomposition

Description
    The cloud over a decomposed mesh (decomposePar, -parallel): each
    processor owns the particles in its cells, and before the neighbour
    search of a step receives a halo of copies of the other processors'
    particles within haloWidth of its mesh's bounding box. Every pass of a
    step then runs on owned and halo particles alike; the halo is wide
    enough for the chain of passes that the owned particles' new state
    depends on (sphSystem::haloWidth), so that it equals the serial run's,
    and is dropped at the end of the step.

    Ownership: where every processor's cells fill its bounding box (simple
    and hierarchical decompositions of a box), the box, half open towards
    the neighbour processor, decides; otherwise the mesh's cells
    (findCell). A particle that leaves every processor's region but not the
    global bounds would be lost: the exchange counts the particles and
    stops the run if one is.

    Everything is a no-op in a serial run.

SourceFiles
    sphDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef sphDecomposition_H
#define sphDecomposition_H

#include "polyMesh.H"
#include "sphParticles.H"

namespace Foam
{

class sphDecomposition
{
    const polyMesh& mesh_;

    //- The bounds of the whole mesh and of every processor's mesh
    boundBox domain_;
    List<boundBox> procBounds_;

    //- Every processor's cells fill its bounding box
    bool boxes_;

    //- In bb, the faces shared with a neighbour half open
    bool inBox(const boundBox& bb, const point& p) const;

    //- Does this processor own a particle at p?
    bool owns(const point& p) const;

    //- gather() of this processor's copy of its particles
    sphParticles gatherLocal(sphParticles&& local) const;

    //- Send the particles idx[q] to processor q, receive theirs
    static List<sphParticles> sendReceive
    (
        const sphParticles& cloud,
        const List<DynamicList<label>>& idx
    );


public:

    explicit sphDecomposition(const polyMesh& mesh);

    //- Keep the particles of a full set that this processor owns (a
    //  particle on a shared face to the lowest processor)
    void distribute(sphParticles& cloud) const;

    //- Move the particles that left this processor's cells to their new
    //  owner; then receive the halo of the others within haloWidth
    void exchange(sphParticles& cloud, const scalar haloWidth) const;

    //- The particles of all processors on the master, ordered by origId
    //  (empty elsewhere); in a serial run the cloud so ordered
    sphParticles gather(const sphParticles& cloud) const;

    //- The same, with p (a field of the cloud) carried in the cloud's p
    sphParticles gather
    (
        const sphParticles& cloud,
        const scalarField& p
    ) const;

    //- Particles owned by each processor (on every processor)
    labelList nPerProcessor(const sphParticles& cloud) const;

    //- Log the particles per processor and the largest over the mean
    void report(const sphParticles& cloud) const;
};

} // End namespace Foam

#endif
