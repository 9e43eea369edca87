#include "collisionRegime.H"

const Foam::Enum<Foam::collisionRegime::regime>
Foam::collisionRegime::names
({
    { regime::none, "none" },
    { regime::coalescence, "coalescence" },
    { regime::flocculation, "flocculation" },
    { regime::fragmentation, "fragmentation" },
    { regime::bouncing, "bouncing" },
    { regime::reflexiveSeparation, "reflexiveSeparation" },
    { regime::stretchingSeparation, "stretchingSeparation" },
});


Foam::collisionRegime::collisionRegime(const dictionary& dict)
:
    satelliteMassFraction_
    (
        dict.getOrDefault<scalar>("satelliteMassFraction", 0.1)
    ),
    minSatelliteParticles_
    (
        dict.getOrDefault<label>("minSatelliteParticles", 2)
    ),
    mixingThreshold_(dict.getOrDefault<scalar>("mixingThreshold", 0.02)),
    penetrationThreshold_
    (
        dict.getOrDefault<scalar>("penetrationThreshold", 0.3)
    ),
    reflexiveMaxB_(dict.getOrDefault<scalar>("reflexiveMaxB", 0.3))
{
    if (satelliteMassFraction_ <= 0 || satelliteMassFraction_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'satelliteMassFraction' in " << dict.name()
            << " must be in (0, 1), but is " << satelliteMassFraction_ << nl
            << exit(FatalIOError);
    }
    if
    (
        minSatelliteParticles_ < 1 || mixingThreshold_ <= 0
     || penetrationThreshold_ <= 0
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'minSatelliteParticles', 'mixingThreshold' and "
            << "'penetrationThreshold' in " << dict.name()
            << " must be positive" << nl
            << exit(FatalIOError);
    }
}


Foam::collisionRegime::counts Foam::collisionRegime::count
(
    const List<sphCluster>& clusters,
    const scalar smallestDropMass
) const
{
    counts c;
    for (const sphCluster& cl : clusters)
    {
        if (isDrop(cl, smallestDropMass))
        {
            ++c.nDrops;
        }
        else if (cl.nParticles >= minSatelliteParticles_)
        {
            ++c.nSatellites;
        }
        else
        {
            ++c.nStrays;
        }
    }
    return c;
}


Foam::collisionRegime::regime Foam::collisionRegime::classify
(
    const List<sphCluster>& clusters,
    const scalar smallestDropMass,
    const scalar mixingIndex,
    const scalar penetration,
    const bool everMerged,
    const bool everTouched,
    const scalar impactParameter,
    const vector& axis
) const
{
    const counts c = count(clusters, smallestDropMass);

    if (!everTouched)
    {
        return regime::none;
    }

    if (c.nDrops <= 1)
    {
        if (c.nSatellites > 0)
        {
            return regime::fragmentation;
        }
        return
            merged(mixingIndex, penetration)
          ? regime::coalescence
          : regime::flocculation;
    }

    // Two or more drops again: bouncing if they never merged
    if (!everMerged)
    {
        return regime::bouncing;
    }
    if (impactParameter >= reflexiveMaxB_)
    {
        return regime::stretchingSeparation;
    }
    return
        partAlong(clusters, axis)
      ? regime::reflexiveSeparation
      : regime::fragmentation;
}


bool Foam::collisionRegime::partAlong
(
    const List<sphCluster>& clusters,
    const vector& axis
)
{
    if (clusters.size() < 2)
    {
        return false;
    }
    // The clusters are sorted by mass, largest first
    const vector d = clusters[1].centre - clusters[0].centre;
    const scalar along = mag(d & axis);
    return along >= mag(d - (d & axis)*axis);
}


Foam::scalar Foam::collisionRegime::penetration
(
    const UList<point>& x,
    const UList<scalar>& mass,
    const UList<label>& dropId,
    const scalar contactDistance
)
{
    vector mx[2] = {Zero, Zero};
    scalar m[2] = {0, 0};
    forAll(x, i)
    {
        const label d = dropId[i];
        if (d == 0 || d == 1)
        {
            m[d] += mass[i];
            mx[d] += mass[i]*x[i];
        }
    }
    if (m[0] <= 0 || m[1] <= 0)
    {
        return 0;
    }
    return 1 - mag(mx[1]/m[1] - mx[0]/m[0])/contactDistance;
}
