/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphParticles

Description
    The SPH particle cloud as a structure of arrays: one contiguous array per
    property, so that loops vectorise, split across threads and pack into
    buffers for halo exchange.

    The time-integration state is (x, U, rho, e) with the rates (dUdt, drhodt,
    dedt, dxXSPH) of the last evaluation, which the leapfrog reuses for the
    first kick of the next step: a restart reads both, so it continues
    exactly.

SourceFiles
    sphParticles.C

\*---------------------------------------------------------------------------*/

#ifndef sphParticles_H
#define sphParticles_H

#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"
#include "boolList.H"
#include "Istream.H"
#include "Ostream.H"

namespace Foam
{

class sphParticles
{
public:

    // State

        //- Position [m]
        vectorField x;

        //- Velocity [m/s]
        vectorField U;

        //- Density [kg/m^3]
        scalarField rho;

        //- Specific internal energy [J/kg]
        scalarField e;

        //- Mass [kg]
        scalarField mass;

        //- Drop the particle started in
        labelList dropId;

        //- Index at creation, unchanged by reordering
        labelList origId;

        //- Processor that owns the particle; in a parallel run another
        //  processor's number marks a halo copy of its particle
        labelList procId;


    // Rates of the last evaluation

        vectorField dUdt;
        scalarField drhodt;
        scalarField dedt;

        //- XSPH velocity correction (eq. 15)
        vectorField dxXSPH;


    // Derived

        //- Pressure [Pa]
        scalarField p;

        //- Sound speed [m/s]
        scalarField c;

        //- Number density sum_j W_ij [1/m^3]
        scalarField n;

        //- Colour sum_j V_j W_ij and its gradient at the last rate
        //  evaluation, for a surface force that lags its normals by one
        //  step: empty until such a model sizes them (0 where not yet
        //  evaluated); a cache that the const rate evaluation refreshes,
        //  hence mutable
        mutable scalarField colour;
        mutable vectorField gradColour;


    // Member functions

        //- The colour cache holds an evaluation for every particle (a
        //  summed colour is at least V_i W(0) > 0)
        bool colourCached() const
        {
            return colour.size() == size() && size() && min(colour) > 0;
        }

        label size() const
        {
            return x.size();
        }

        //- A cube of nSide^3 particles at rest on a cubic lattice of
        //  spacing dx from the origin, density rho0, mass rho0 dx^3
        static sphParticles cube
        (
            const label nSide,
            const scalar dx,
            const scalar rho0
        );

        //- Resize every array
        void setSize(const label n);

        //- Reorder every array: new[k] = old[newToOld[k]]
        void reorder(const labelList& newToOld);

        //- Keep the particles flagged true, drop the others
        void keep(const boolList& keepFlags);

        //- Append the particles of another cloud
        void append(const sphParticles& other);

        //- The particles idx, as a new cloud
        sphParticles subset(const labelUList& idx) const;

        //- Every array to a stream (for Pstream), and back
        void write(Ostream& os) const;
        void read(Istream& is);

        //- Total mass
        scalar totalMass() const;

        //- Linear momentum
        vector momentum() const;

        //- Kinetic energy
        scalar kineticEnergy() const;

        //- Internal energy sum m e
        scalar internalEnergy() const;

        //- Largest speed
        scalar maxSpeed() const;
};

} // End namespace Foam

#endif
