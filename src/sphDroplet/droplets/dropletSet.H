/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::dropletSet

Description
    The drops of constant/dropletProperties and the particles that fill them.

    \verbatim
        particlesPerDrop 4700;          // or: spacing 1.44e-6; [m]
        jitter          0;              // optional: random displacement of
                                        // the lattice points, fraction of dx
        seed            1;              // optional: of the jitter
        maxParticles    1e8;            // optional: refuse more particles
        drops
        {
            left
            {
                centre      (-16.5e-6 0 0);     // [m]
                diameter    30e-6;              // [m]; or semiAxes (a b c)
                velocity    (1 0 0);            // [m/s]
                stretchLattice false;           // optional, with semiAxes
            }
            right { ... }
        }
    \endverbatim

    particlesPerDrop sets the spacing dx from the largest drop's volume V:
    dx = (V/N)^(1/3). Each drop is filled with the round(V_d/dx^3) points of
    a cubic lattice centred on it that lie closest to its centre (in the
    ellipsoid's normalised radius), so the largest drop holds exactly N
    particles and every drop's particle volume N_d dx^3 matches its volume.
    Each particle has mass rho0 dx^3, density rho0 and the drop's velocity.
    With stretchLattice true, an ellipsoid is instead the lattice sphere of
    its volume stretched by a_i/(abc)^(1/3) along each axis (the volume of
    every particle is kept): the arrangement's rest state is then the
    sphere, not the ellipsoid, as a drop deformed from rest would have it
    (validation/oscillatingDrop).
    The lattices of two equal drops are mirror images; a jitter (a uniform
    random displacement of up to jitter*dx in each direction, reproducible
    from its seed) breaks that symmetry, which otherwise keeps every
    particle on its own side of a head-on contact plane.

    Checked, each with a FatalIOError naming the file and the entry: unknown
    or missing entries, non-positive sizes, zero particles, overlapping drops
    and particles outside the mesh.

SourceFiles
    dropletSet.C

\*---------------------------------------------------------------------------*/

#ifndef dropletSet_H
#define dropletSet_H

#include "dictionary.H"
#include "sphParticles.H"
#include "polyMesh.H"

namespace Foam
{

class dropletSet
{
    // Private data

        //- Drop names, in dictionary order (dropId is the index)
        wordList names_;

        //- Centres, semi-axes and velocities
        vectorField centres_;
        vectorField semiAxes_;
        vectorField velocities_;

        //- Fill drop d with a stretched sphere of the lattice
        boolList stretch_;

        //- Particle spacing [m]
        scalar dx_;

        //- Random displacement of the lattice points, fraction of dx
        scalar jitter_;

        //- Seed of the jitter
        label seed_;


    // Private member functions

        //- Lattice points of drop d (relative to its centre)
        vectorField dropLattice(const label d, const label nTarget) const;

        //- Normalised ellipsoidal radius^2 of point p in drop d
        scalar radius2(const label d, const point& p) const;


public:

    // Constructors

        //- Read and check constant/dropletProperties
        explicit dropletSet(const dictionary& dict);


    // Member functions

        //- The n points of the cubic lattice of spacing dx (one at the
        //  origin) closest to the origin, by |p_i/a_i|^2: a drop's lattice
        //  before any stretch (ties in a fixed order)
        static vectorField latticePoints
        (
            const vector& a,
            const scalar dx,
            const label n
        );

        //- Particle spacing
        scalar dx() const
        {
            return dx_;
        }

        const wordList& names() const
        {
            return names_;
        }

        const vectorField& centres() const
        {
            return centres_;
        }

        const vectorField& semiAxes() const
        {
            return semiAxes_;
        }

        const vectorField& velocities() const
        {
            return velocities_;
        }

        //- Fill the drops with particles; check them against each other
        //  and the mesh (dict names the entries in errors)
        sphParticles particles
        (
            const dictionary& dict,
            const polyMesh& mesh,
            const scalar rho0
        ) const;
};

} // End namespace Foam

#endif
