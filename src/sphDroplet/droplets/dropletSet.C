#include "dropletSet.H"
#include "sphDictionaryCheck.H"
#include "mathematicalConstants.H"
#include "SortableList.H"
#include "Random.H"

namespace
{
    // Default of maxParticles: far beyond a 2-core machine's memory budget
    const Foam::scalar maxParticlesDefault = 1e8;
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dropletSet::dropletSet(const dictionary& dict)
:
    names_(),
    centres_(),
    semiAxes_(),
    velocities_(),
    stretch_(),
    dx_(0),
    jitter_(dict.getOrDefault<scalar>("jitter", 0)),
    seed_(dict.getOrDefault<label>("seed", 1))
{
    sphTools::checkKeywords
    (
        dict,
        {
            "spacing", "particlesPerDrop", "drops", "jitter", "seed",
            "maxParticles"
        }
    );
    if (jitter_ < 0 || jitter_ >= 0.5)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'jitter' in " << dict.name()
            << " must be in [0, 0.5), but is " << jitter_ << nl
            << exit(FatalIOError);
    }

    const dictionary& dropsDict = dict.subDict("drops");
    names_ = dropsDict.toc();

    if (names_.empty())
    {
        FatalIOErrorInFunction(dropsDict)
            << "Entry 'drops' in " << dict.name()
            << " holds no drops: zero particles" << nl
            << exit(FatalIOError);
    }

    const label nDrops = names_.size();
    centres_.setSize(nDrops);
    semiAxes_.setSize(nDrops);
    velocities_.setSize(nDrops);
    stretch_.setSize(nDrops);

    forAll(names_, d)
    {
        if (!dropsDict.isDict(names_[d]))
        {
            FatalIOErrorInFunction(dropsDict)
                << "Entry 'drops/" << names_[d] << "' in " << dict.name()
                << " is not a dictionary" << nl
                << exit(FatalIOError);
        }
        const dictionary& dropDict = dropsDict.subDict(names_[d]);
        sphTools::checkKeywords
        (
            dropDict,
            {"centre", "diameter", "semiAxes", "velocity", "stretchLattice"}
        );
        stretch_[d] = dropDict.getOrDefault<bool>("stretchLattice", false);

        centres_[d] = dropDict.get<vector>("centre");
        velocities_[d] = dropDict.get<vector>("velocity");
        for (const word key : {"centre", "velocity"})
        {
            const vector v(key == "centre" ? centres_[d] : velocities_[d]);
            if (!(cmptMax(cmptMag(v)) < GREAT))
            {
                FatalIOErrorInFunction(dropDict)
                    << "Entry '" << key << "' of drop 'drops/" << names_[d]
                    << "' in " << dict.name() << " must be finite, but is "
                    << v << nl
                    << exit(FatalIOError);
            }
        }

        const bool hasD = dropDict.found("diameter");
        const bool hasAxes = dropDict.found("semiAxes");
        if (hasD == hasAxes)
        {
            FatalIOErrorInFunction(dropDict)
                << "Drop 'drops/" << names_[d] << "' in " << dict.name()
                << " needs exactly one of the entries 'diameter' and"
                << " 'semiAxes'" << nl
                << exit(FatalIOError);
        }
        if (hasD)
        {
            const scalar D = sphTools::getPositive(dropDict, "diameter");
            semiAxes_[d] = vector::uniform(0.5*D);
        }
        else
        {
            semiAxes_[d] = dropDict.get<vector>("semiAxes");
            if (cmptMin(semiAxes_[d]) <= 0)
            {
                FatalIOErrorInFunction(dropDict)
                    << "Entry 'semiAxes' of drop 'drops/" << names_[d]
                    << "' in " << dict.name() << " must be positive, but is "
                    << semiAxes_[d] << nl
                    << exit(FatalIOError);
            }
        }
    }

    // Resolution: exactly one of spacing and particlesPerDrop
    const bool hasDx = dict.found("spacing");
    const bool hasN = dict.found("particlesPerDrop");
    if (hasDx == hasN)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " needs exactly one of the"
            << " entries 'spacing' and 'particlesPerDrop'" << nl
            << exit(FatalIOError);
    }

    // Checked as a scalar: a count beyond the range of a label (1e13) is an
    // absurd count, not a parse error
    scalar nPerDrop = 0;
    if (hasDx)
    {
        dx_ = sphTools::getPositive(dict, "spacing");
    }
    else
    {
        nPerDrop = dict.get<scalar>("particlesPerDrop");
        if (!(nPerDrop < labelMax) || nPerDrop != std::round(nPerDrop))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'particlesPerDrop' in " << dict.name()
                << " must be a whole number of particles (at most"
                << " maxParticles, default " << maxParticlesDefault
                << "), but is " << nPerDrop << nl
                << exit(FatalIOError);
        }
        const label N = label(nPerDrop);
        if (N <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'particlesPerDrop' in " << dict.name()
                << " must be positive, but is " << N << ": zero particles"
                << nl << exit(FatalIOError);
        }

        scalar Vmax = 0;
        forAll(semiAxes_, d)
        {
            Vmax = max(Vmax, cmptProduct(semiAxes_[d]));
        }
        Vmax *= 4.0/3.0*constant::mathematical::pi;
        dx_ = cbrt(Vmax/N);
    }

    // Refuse an absurd resolution before anything is allocated: the lattice
    // of each drop holds about its volume over dx^3 particles
    const scalar maxParticles =
        sphTools::getPositiveOrDefault
        (
            dict, "maxParticles", maxParticlesDefault
        );
    scalar nTotal = 0;
    forAll(semiAxes_, d)
    {
        nTotal +=
            4.0/3.0*constant::mathematical::pi*cmptProduct(semiAxes_[d])
           /pow3(dx_);
    }
    if (!(nTotal <= maxParticles))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << (hasDx ? "spacing" : "particlesPerDrop")
            << "' in " << dict.name() << " makes about " << nTotal
            << " particles, more than maxParticles = " << maxParticles
            << " (an optional entry of the same dictionary)" << nl
            << exit(FatalIOError);
    }

    Info<< "Drops: " << nDrops << ", particle spacing dx = " << dx_ << " m"
        << endl;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::dropletSet::radius2(const label d, const point& p) const
{
    const vector r(p - centres_[d]);
    return
        sqr(r.x()/semiAxes_[d].x())
      + sqr(r.y()/semiAxes_[d].y())
      + sqr(r.z()/semiAxes_[d].z());
}


Foam::vectorField Foam::dropletSet::dropLattice
(
    const label d,
    const label nTarget
) const
{
    // A stretched drop: the lattice sphere of the same volume, stretched
    const scalar Req = cbrt(cmptProduct(semiAxes_[d]));
    const vector a(stretch_[d] ? vector::uniform(Req) : semiAxes_[d]);
    const vector stretch(cmptDivide(semiAxes_[d], a));
    vectorField lattice(latticePoints(a, dx_, nTarget));
    forAll(lattice, k)
    {
        lattice[k] = cmptMultiply(stretch, lattice[k]);
    }
    return lattice;
}


Foam::vectorField Foam::dropletSet::latticePoints
(
    const vector& a,
    const scalar dx,
    const label n
)
{
    const label ix = label(ceil(a.x()/dx)) + 2;
    const label iy = label(ceil(a.y()/dx)) + 2;
    const label iz = label(ceil(a.z()/dx)) + 2;

    DynamicList<point> pts;
    DynamicList<scalar> r2;
    for (label k = -iz; k <= iz; ++k)
    {
        for (label j = -iy; j <= iy; ++j)
        {
            for (label i = -ix; i <= ix; ++i)
            {
                const vector p(i*dx, j*dx, k*dx);
                pts.append(p);
                r2.append
                (
                    sqr(p.x()/a.x()) + sqr(p.y()/a.y()) + sqr(p.z()/a.z())
                );
            }
        }
    }

    // The n points closest to the centre; stable for equal radii
    labelList order;
    sortedOrder(r2, order);

    vectorField lattice(min(n, order.size()));
    forAll(lattice, k)
    {
        lattice[k] = pts[order[k]];
    }
    return lattice;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::sphParticles Foam::dropletSet::particles
(
    const dictionary& dict,
    const polyMesh& mesh,
    const scalar rho0
) const
{
    const dictionary& dropsDict = dict.subDict("drops");
    const scalar dx3 = pow3(dx_);

    sphParticles cloud;
    label nTotal = 0;
    Random rnd(seed_);

    forAll(names_, d)
    {
        const dictionary& dropDict = dropsDict.subDict(names_[d]);
        const scalar V =
            4.0/3.0*constant::mathematical::pi*cmptProduct(semiAxes_[d]);
        const label nd = label(V/dx3 + 0.5);

        if (nd <= 0)
        {
            FatalIOErrorInFunction(dropDict)
                << "Drop 'drops/" << names_[d] << "' in " << dict.name()
                << " is smaller than one particle of spacing " << dx_
                << " m: zero particles" << nl
                << exit(FatalIOError);
        }

        const vectorField lattice(dropLattice(d, nd));

        sphParticles drop;
        drop.setSize(lattice.size());
        forAll(lattice, k)
        {
            drop.x[k] = centres_[d] + lattice[k];
            if (jitter_ > 0)
            {
                drop.x[k] +=
                    2*jitter_*dx_
                   *(rnd.sample01<vector>() - vector::uniform(0.5));
            }
            drop.U[k] = velocities_[d];
            drop.rho[k] = rho0;
            drop.e[k] = 0;
            drop.mass[k] = rho0*dx3;
            drop.dropId[k] = d;
            drop.origId[k] = nTotal + k;
        }

        // Inside the mesh (of some processor, in a parallel run)
        boolList inMesh(drop.size());
        forAll(drop.x, k)
        {
            inMesh[k] = (mesh.findCell(drop.x[k]) >= 0);
        }
        if (Pstream::parRun())
        {
            Pstream::listCombineGather(inMesh, orEqOp<bool>());
            Pstream::listCombineScatter(inMesh);
        }
        forAll(drop.x, k)
        {
            if (!inMesh[k])
            {
                FatalIOErrorInFunction(dropDict)
                    << "Drop 'drops/" << names_[d] << "' in " << dict.name()
                    << " (entry 'centre' " << centres_[d] << ")"
                    << " reaches outside the mesh, bounds "
                    << mesh.bounds() << ", at " << drop.x[k] << nl
                    << exit(FatalIOError);
            }
        }

        // Not inside another drop
        forAll(names_, other)
        {
            if (other == d) continue;
            forAll(drop.x, k)
            {
                if (radius2(other, drop.x[k]) <= 1)
                {
                    FatalIOErrorInFunction(dropDict)
                        << "Drops 'drops/" << names_[d] << "' and 'drops/"
                        << names_[other] << "' in " << dict.name()
                        << " overlap (entries 'centre' " << centres_[d]
                        << " and " << centres_[other] << ")" << nl
                        << exit(FatalIOError);
                }
            }
        }

        Info<< "    drop " << names_[d] << ": " << drop.size()
            << " particles, centre " << centres_[d] << ", semi-axes "
            << semiAxes_[d] << ", velocity " << velocities_[d] << endl;

        nTotal += drop.size();
        cloud.append(drop);
    }

    Info<< "Particles: " << nTotal << ", mass " << cloud.totalMass()
        << " kg" << nl << endl;

    return cloud;
}
