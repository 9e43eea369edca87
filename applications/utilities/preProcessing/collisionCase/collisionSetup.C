#include "collisionSetup.H"
#include "surfaceTension.H"
#include "ashgrizPoo.H"
#include "dimensionSet.H"
#include "mathematicalConstants.H"
#include "wordRes.H"
#include "sphSystem.H"

namespace Foam
{

// Known entries: a misspelt one is an error, not a silent default
static const wordList topEntries
({
    "FoamFile", "liquid", "gas", "diameter", "sizeRatio", "weberNumber",
    "relativeVelocity", "impactParameter", "initialGap", "endTime",
    "writeInterval", "vof", "sph", "variables"
});
static const wordList liquidEntries({"rho", "mu", "sigma"});
static const wordList gasEntries({"densityRatio", "viscosityRatio"});
static const wordList vofEntries
({
    "cellsPerRadius", "wedgeAngle", "maxCo", "domain"
});
static const wordList sphEntries
({
    "particlesPerDrop", "soundSpeedFactor", "soundSpeed", "alpha", "maxCo",
    "domain", "surfaceTension", "properties"
});

// The sphProperties entries that collisionCase sets from the collisionDict
static const wordList setFromCollision
({
    "artificialViscosity/alpha", "equationOfState/rho0", "equationOfState/c0",
    "surfaceTension/sigma", "surfaceTension/model", "viscosity/mu"
});


static void checkKnown(const dictionary& dict, const wordList& known)
{
    for (const entry& e : dict)
    {
        if (!known.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "unknown entry '" << e.keyword() << "' in "
                << dict.name() << nl << "    known entries: "
                << flatOutput(known) << nl << exit(FatalIOError);
        }
    }
}


// A sub-dictionary of known entries; an empty one if it is optional and
// missing
static const dictionary& subDictOf
(
    const dictionary& dict,
    const word& key,
    const wordList& known,
    const bool optional
)
{
    const dictionary* d = dict.findDict(key, keyType::LITERAL);
    if (d)
    {
        checkKnown(*d, known);
        return *d;
    }
    if (dict.found(key, keyType::LITERAL) || !optional)
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' in " << dict.name()
            << (dict.found(key) ? " must be a sub-dictionary" : " missing")
            << exit(FatalIOError);
    }
    return dictionary::null;
}


// A number [units optional, checked] in [lo, hi] (lo excluded when
// loOpen); a missing entry takes deflt, or is an error when deflt is null
static scalar number
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar lo,
    const bool loOpen,
    const scalar hi,
    const scalar* deflt = nullptr
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e)
    {
        if (deflt)
        {
            return *deflt;
        }
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' missing in " << dict.name()
            << exit(FatalIOError);
    }
    if (!e->isStream())
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' in " << dict.name()
            << " must be a number, not a sub-dictionary" << exit(FatalIOError);
    }

    ITstream& is = e->stream();
    scalar mult = 1;
    token t(is);
    if (t == token::BEGIN_SQR)
    {
        is.putBack(t);
        dimensionSet given(dimless);
        given.read(is, mult);
        if (given != dims)
        {
            FatalIOErrorInFunction(is)
                << "entry '" << key << "': units " << given
                << " where " << dims << " are expected" << exit(FatalIOError);
        }
        is >> t;
    }
    if (!t.isNumber() || !is.eof())
    {
        FatalIOErrorInFunction(is)
            << "entry '" << key << "': expected one number, got "
            << e->stream() << exit(FatalIOError);
    }
    const scalar x = mult*t.number();
    if (!std::isfinite(x) || x < lo || (loOpen && x == lo) || x > hi)
    {
        FatalIOErrorInFunction(is)
            << "entry '" << key << "': " << x << " is out of range (must be "
            << (loOpen ? "> " : ">= ") << lo;
        if (hi < VGREAT)
        {
            FatalIOError<< " and <= " << hi;
        }
        FatalIOError<< ")" << exit(FatalIOError);
    }
    return x;
}


static label integer
(
    const dictionary& dict,
    const word& key,
    const label lo,
    const label hi,
    const label deflt
)
{
    const scalar d(deflt);
    const scalar x = number(dict, key, dimless, lo, false, hi, &d);
    if (x != std::round(x))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' in " << dict.name() << ": " << x
            << " is not an integer" << exit(FatalIOError);
    }
    return label(x);
}


// Exactly one (or, with atMostOne, at most one) of two entries
static bool eitherOf
(
    const dictionary& dict,
    const word& a,
    const word& b,
    const bool atMostOne = false
)
{
    const bool hasA = dict.found(a, keyType::LITERAL);
    const bool hasB = dict.found(b, keyType::LITERAL);
    if ((hasA && hasB) || (!atMostOne && !hasA && !hasB))
    {
        FatalIOErrorInFunction(dict)
            << "give " << (atMostOne ? "at most" : "exactly") << " one of the"
            << " entries '" << a << "' and '" << b << "' in " << dict.name()
            << exit(FatalIOError);
    }
    return hasA;
}

} // End namespace Foam


Foam::collisionSetup::collisionSetup(const dictionary& dict)
:
    params(1, 1, 0, 0, 0, 1)
{
    checkKnown(dict, topEntries);
    const dictionary& liquid = subDictOf(dict, "liquid", liquidEntries, false);
    const dictionary& gas = subDictOf(dict, "gas", gasEntries, true);
    const dictionary& vof = subDictOf(dict, "vof", vofEntries, true);
    const dictionary& sph = subDictOf(dict, "sph", sphEntries, true);

    rho = number(liquid, "rho", dimDensity, 0, true, VGREAT);
    mu = number(liquid, "mu", dimDynamicViscosity, 0, true, VGREAT);
    sigma = number(liquid, "sigma", dimForce/dimLength, 0, true, VGREAT);
    // The gas is interFoam's stand-in for vacuum: by default air's ratios
    // to water, which an SPH-only case does not use
    const scalar rhoRatio = 1e-3, muRatio = 0.018;
    densityRatio =
        number(gas, "densityRatio", dimless, 0, true, 1e-3, &rhoRatio);
    viscosityRatio =
        number(gas, "viscosityRatio", dimless, 0, true, 1, &muRatio);

    D = number(dict, "diameter", dimLength, 0, true, VGREAT);
    const scalar one = 1, zero = 0, tenth = 0.1;
    sizeRatio = number(dict, "sizeRatio", dimless, 0, true, 1, &one);
    B = number(dict, "impactParameter", dimless, 0, false, 0.95, &zero);
    Ds = sizeRatio*D;
    if (eitherOf(dict, "weberNumber", "relativeVelocity"))
    {
        We = number(dict, "weberNumber", dimless, 0, true, VGREAT);
        V = collisionParameters::weberVelocity(We, rho, sigma, Ds);
    }
    else
    {
        V = number(dict, "relativeVelocity", dimVelocity, 0, true, VGREAT);
        We = rho*sqr(V)*Ds/sigma;
    }
    gap = number(dict, "initialGap", dimless, 0, true, 1, &tenth);
    endTime = number(dict, "endTime", dimTime, 0, true, VGREAT);
    writeInterval = number(dict, "writeInterval", dimTime, 0, true, VGREAT);
    if (writeInterval > endTime)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'writeInterval' in " << dict.name() << ": "
            << writeInterval << " is larger than endTime " << endTime
            << exit(FatalIOError);
    }

    cellsPerRadius = integer(vof, "cellsPerRadius", 3, 200, 15);
    const scalar five = 5, co = 0.3;
    wedgeAngle = number(vof, "wedgeAngle", dimless, 0, true, 10, &five);
    vofMaxCo = number(vof, "maxCo", dimless, 0, true, 1, &co);

    headOn = (B == 0);
    domain = headOn ? vector(6, 3.5, 3.5) : vector(6, 3, 2);
    if (vof.found("domain"))
    {
        domain = vof.get<vector>("domain");
        if (cmptMin(domain) < 1.5)
        {
            FatalIOErrorInFunction(vof)
                << "entry 'domain' in " << vof.name() << ": every half-length"
                << " must be >= 1.5 radii of the larger drop, not " << domain
                << exit(FatalIOError);
        }
    }

    particlesPerDrop = integer(sph, "particlesPerDrop", 10, 10000000, 1000);
    if (eitherOf(sph, "soundSpeed", "soundSpeedFactor", true))
    {
        c0 = number(sph, "soundSpeed", dimVelocity, 0, true, VGREAT);
    }
    else
    {
        const scalar ten = 10;
        c0 = number(sph, "soundSpeedFactor", dimless, 1, false, VGREAT, &ten)*V;
    }
    // No artificial viscosity and a step at which the energy-consistent
    // surface force conserves energy (the template's models)
    const scalar alpha = 0, sphCo = 0.1;
    sphAlpha = number(sph, "alpha", dimless, 0, false, 1, &alpha);
    sphMaxCo = number(sph, "maxCo", dimless, 0, true, 1, &sphCo);

    // A surface-tension model known to the solver; empty: the template's
    sphSurfaceTension = sph.getOrDefault<word>("surfaceTension", word::null);
    const wordList models
    (
        surfaceTension::dictionaryConstructorTablePtr_->sortedToc()
    );
    if (!sphSurfaceTension.empty() && !models.found(sphSurfaceTension))
    {
        FatalIOErrorInFunction(sph)
            << "entry 'surfaceTension' in " << sph.name() << ": unknown model "
            << sphSurfaceTension << nl << "    valid models: "
            << flatOutput(models) << exit(FatalIOError);
    }

    // sph/properties: entries of the solver's sphProperties, merged last
    {
        const dictionary& props =
            subDictOf(sph, "properties", sphSystem::propertyNames, true);
        for (const word& key : setFromCollision)
        {
            if (props.csearchScoped(key, keyType::LITERAL).found())
            {
                FatalIOErrorInFunction(props)
                    << "entry '" << key << "' in " << props.name()
                    << " is set from the collisionDict (liquid, sph/alpha,"
                    << " sph/soundSpeed(Factor), sph/surfaceTension):"
                    << " give it there" << exit(FatalIOError);
            }
        }
        sphProperties = props;
    }

    dx = Ds/2/cellsPerRadius;
    sphSpacing =
        D*Foam::cbrt(constant::mathematical::pi/6/particlesPerDrop);
    params = collisionParameters(D, sizeRatio, V, B, gap, rho);

    const vector bound(sphBound());
    sphDomain = sph.getOrDefault<vector>("domain", bound);
    if (!(sphDomain.x() >= bound.x() && sphDomain.y() >= bound.y()
       && sphDomain.z() >= bound.z()))
    {
        FatalIOErrorInFunction(sph)
            << "entry 'domain' in " << sph.name() << ": the half-lengths "
            << sphDomain << " (radii of the larger drop) cannot hold the drops"
            << " until endTime " << endTime << " s; they need at least "
            << bound << " (or leave the entry out)" << exit(FatalIOError);
    }
}


Foam::vector Foam::collisionSetup::sphBound() const
{
    FixedList<point, 2> c;
    FixedList<vector, 2> U;
    params.layout(c, U);
    const scalar Rl = D/2, radii[2] = {D/2, Ds/2};

    // Coalescence's largest sheet: a disc whose two faces' surface energy is
    // the drops' plus all the kinetic energy, Dm^2 = 2 (E/(pi sigma) + D^2 + Ds^2)
    const scalar pi = constant::mathematical::pi;
    const scalar ml = rho*pi*pow3(D)/6, ms = rho*pi*pow3(Ds)/6;
    const scalar E = 0.5*ml*ms/(ml + ms)*sqr(V);
    const scalar sheet = 0.5*Foam::sqrt(2*(E/(pi*sigma) + sqr(D) + sqr(Ds)));

    // Twice that, so that a sheet spread too wide (a scheme's error, which
    // the comparison is to show) is not clipped by the box
    vector h(vector::uniform(2*sheet));
    for (label k = 0; k < 2; ++k)
    {
        const scalar travel = mag(U[k])*endTime + radii[k];
        h.x() = max(h.x(), mag(c[k].x()) + travel);
        if (!headOn)
        {
            h.y() = max(h.y(), mag(c[k].y()) + travel);
        }
    }
    // Half a radius more, so that the liquid at the bound is inside
    return h/Rl + vector::uniform(0.5);
}


Foam::scalar Foam::collisionSetup::capillaryDeltaT() const
{
    const scalar rhoAvg = 0.5*rho*(1 + densityRatio);
    return Foam::sqrt
    (
        rhoAvg*pow3(dx)/(constant::mathematical::twoPi*sigma)
    );
}


Foam::dictionary Foam::collisionSetup::parametersDict() const
{
    dictionary d;
    d.add("rho", rho);
    d.add("mu", mu);
    d.add("sigma", sigma);
    d.add("densityRatio", densityRatio);
    d.add("viscosityRatio", viscosityRatio);
    d.add("writeInterval", writeInterval);
    d.add("weberNumber", We);
    d.add("relativeVelocity", V);
    d.add("impactParameter", B);
    d.add("sizeRatio", sizeRatio);
    d.add("diameter", D);
    d.add("diameterSmall", Ds);
    d.add("ohnesorgeNumber", ohnesorge());
    d.add("reynoldsNumber", reynolds());
    d.add("weberReflexive", ashgrizPoo::reflexiveWeber(B, sizeRatio));
    d.add("weberStretching", ashgrizPoo::stretchingWeber(B, sizeRatio));
    d.add("expectedRegime", ashgrizPoo::expectedRegimeName(We, B, sizeRatio));
    d.add("headOn", word(headOn ? "true" : "false"));
    d.add("vofCellsPerRadius", cellsPerRadius);
    d.add("vofWedgeAngle", wedgeAngle);
    d.add("vofDomain", domain);
    d.add("vofCellSize", dx);
    d.add("vofVolumeScale", volumeScale());
    d.add("sphSpacing", sphSpacing);
    d.add("sphParticlesPerDrop", particlesPerDrop);
    d.add("sphDomain", sphDomain);
    d.add("sphSoundSpeed", c0);
    return d;
}
