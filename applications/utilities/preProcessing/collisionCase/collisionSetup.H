/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::collisionSetup

Description
    One binary collision as a collisionDict describes it, read with
    OpenFOAM's dictionary (so #include, $var, #eval and units in brackets
    work), checked entry by entry, and the quantities of both cases derived
    from it.

    \verbatim
        liquid { rho 998; mu 1e-3; sigma 0.0728; }
        gas { densityRatio 1e-3; viscosityRatio 0.018; }  // interFoam only;
                                    // optional, these by default
        diameter        300e-6;     // the larger drop
        sizeRatio       1;          // optional: d_small/d_large (<= 1)
        weberNumber     30;         // or: relativeVelocity 2.7;
        impactParameter 0;          // optional
        initialGap      0.1;        // optional: surface gap / d_small
        endTime         2e-3;
        writeInterval   5e-5;
        vof { cellsPerRadius 15; wedgeAngle 5; maxCo 0.3; domain (6 3.5 3.5); }
        sph { particlesPerDrop 2000; soundSpeedFactor 10; alpha 0; maxCo 0.1;
              domain (20 4 4); surfaceTension colourVariation;
              properties { hByDx 2.4; } }
    \endverbatim
    (the vof and sph entries are optional; soundSpeed [m/s] replaces
    soundSpeedFactor; surfaceTension, a model of the solver's, replaces the
    template's colourVariation; properties, entries of sphProperties merged into the
    template's, may not set what the collisionDict sets). Domains are
    half-lengths in radii of the larger drop; the SPH one defaults to
    sphBound() and may not be smaller. An entry may carry its units, e.g.
    rho [kg/m^3] 998, which are checked. Unknown entries are errors, so that a misspelt one is
    not silently left at its default; values of one's own belong in a
    sub-dictionary 'variables' (referenced as $variables.name).

    Every error is a FatalIOError naming the file and the entry, raised
    before anything is written.

SourceFiles
    collisionSetup.C

\*---------------------------------------------------------------------------*/

#ifndef collisionSetup_H
#define collisionSetup_H

#include "collisionParameters.H"
#include "dictionary.H"

namespace Foam
{

struct collisionSetup
{
    // Read from the collisionDict

        scalar rho, mu, sigma;
        scalar densityRatio, viscosityRatio;
        scalar D, sizeRatio, B, We, V, gap;
        scalar endTime, writeInterval;
        label cellsPerRadius;
        scalar wedgeAngle, vofMaxCo;
        vector domain;
        label particlesPerDrop;
        scalar c0, sphAlpha, sphMaxCo;
        word sphSurfaceTension;
        vector sphDomain;

        //- Entries merged into the generated sphProperties (sph/properties)
        dictionary sphProperties;

    // Derived

        //- The smaller diameter
        scalar Ds;

        bool headOn;

        //- VOF cell size, R_small/cellsPerRadius
        scalar dx;

        //- SPH particle spacing, D (pi/6/N)^(1/3)
        scalar sphSpacing;

        //- The collision: sizes, velocity, B and the drops' layout
        collisionParameters params;


    //- Read and check a collisionDict
    explicit collisionSetup(const dictionary& dict);

    scalar ohnesorge() const
    {
        return params.ohnesorge(rho, mu, sigma);
    }

    scalar reynolds() const
    {
        return params.reynolds(rho, mu);
    }

    //- Half-lengths, in radii of the larger drop, of a box that holds the
    //  drops until endTime whatever the outcome: along the collision axis
    //  (and across it, off-centre) each drop moves at most at its initial
    //  speed, since the kinetic energy in the centre-of-mass frame cannot
    //  grow; out of the plane of motion twice the radius of the sheet that
    //  turns all the kinetic energy into surface
    vector sphBound() const;

    //- The capillary time-step limit of Brackbill et al. (1992),
    //  sqrt(rho_avg dx^3/(2 pi sigma)), which interFoam does not apply
    scalar capillaryDeltaT() const;

    //- Volume of the whole domain over the computed one (360/wedge angle,
    //  or 2 for the symmetry plane)
    scalar volumeScale() const
    {
        return headOn ? 360/wedgeAngle : 2;
    }

    //- The derived numbers as dictionary entries, for sphVofCompare
    dictionary parametersDict() const;
};

} // End namespace Foam

#endif
