/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::collisionRegime

Description
    Classifies the outcome of a binary collision from the clusters, the
    mixing index, the penetration and what happened before (whether the
    drops ever formed one cluster):

      - none: the drops have not touched;
      - coalescence: one body that has merged: at least mixingThreshold of
        the particles of each drop crossed the initial contact plane, or
        the drops' centres of mass approached by penetrationThreshold of
        R1 + R2 (two equal drops merged into a sphere: 0.53; a doublet
        with a flat contact: about 0.16). The second test is the one that
        works for head-on collisions of equal drops, whose mirror symmetry
        keeps every particle on its own side of the plane;
      - flocculation: one body (the drops stay attached) without that
        penetration, as in the paper at We 0.18;
      - fragmentation: one body and satellite drops;
      - bouncing: the drops touched and separated without mixing;
      - reflexiveSeparation / stretchingSeparation: the drops merged and
        separated again; reflexive for impact parameters below
        reflexiveMaxB, stretching above. Below reflexiveMaxB the two
        largest drops must part along the collision axis: drops that part
        across it come from a sheet that tore (at high We), and are a
        fragmentation.

    A major drop is a cluster of at least satelliteMassFraction of the
    smallest initial drop's mass; a satellite is a smaller cluster of at
    least minSatelliteParticles particles (single stray particles are
    counted as strays, not satellites).

    \verbatim
        satelliteMassFraction   0.1;
        minSatelliteParticles   2;
        mixingThreshold         0.02;
        penetrationThreshold    0.3;
        reflexiveMaxB           0.3;
    \endverbatim

SourceFiles
    collisionRegime.C

\*---------------------------------------------------------------------------*/

#ifndef collisionRegime_H
#define collisionRegime_H

#include "clusterAnalysis.H"
#include "dictionary.H"
#include "Enum.H"

namespace Foam
{

class collisionRegime
{
public:

    enum class regime
    {
        none,
        coalescence,
        flocculation,
        fragmentation,
        bouncing,
        reflexiveSeparation,
        stretchingSeparation
    };

    static const Enum<regime> names;

    //- Counts of a classification
    struct counts
    {
        label nDrops = 0;
        label nSatellites = 0;
        label nStrays = 0;
    };


private:

    scalar satelliteMassFraction_;
    label minSatelliteParticles_;
    scalar mixingThreshold_;
    scalar penetrationThreshold_;
    scalar reflexiveMaxB_;


public:

    //- Construct from the thresholds (all optional)
    explicit collisionRegime(const dictionary& dict);

    //- Is a cluster a (major) drop, not a satellite or a stray?
    bool isDrop(const sphCluster& cl, const scalar smallestDropMass) const
    {
        return cl.mass >= satelliteMassFraction_*smallestDropMass;
    }

    //- Major drops, satellites and strays among the clusters
    counts count
    (
        const List<sphCluster>& clusters,
        const scalar smallestDropMass
    ) const;

    //- The regime
    regime classify
    (
        const List<sphCluster>& clusters,
        const scalar smallestDropMass,
        const scalar mixingIndex,
        const scalar penetration,
        const bool everMerged,
        const bool everTouched,
        const scalar impactParameter,
        const vector& axis
    ) const;

    //- Do the two largest clusters part along the unit vector axis (the
    //  axial component of the line between their centres the larger)?
    static bool partAlong
    (
        const List<sphCluster>& clusters,
        const vector& axis
    );

    //- Penetration 1 - d/contactDistance, d the distance between the
    //  centres of mass of the particles of drops 0 and 1 (0 when either
    //  drop has no particle)
    static scalar penetration
    (
        const UList<point>& x,
        const UList<scalar>& mass,
        const UList<label>& dropId,
        const scalar contactDistance
    );

    //- Have the drops merged (mixed or penetrated)?
    bool merged(const scalar mixingIndex, const scalar penetration) const
    {
        return
            mixingIndex >= mixingThreshold_
         || penetration >= penetrationThreshold_;
    }
};

} // End namespace Foam

#endif
