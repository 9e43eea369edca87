#include "collisionOutcome.H"
#include "dropPressure.H"
#include "ashgrizPoo.H"
#include "OFstream.H"
#include "OStringStream.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(collisionOutcome, 0);
    addToRunTimeSelectionTable(functionObject, collisionOutcome, dictionary);
}
}


Foam::functionObjects::collisionOutcome::collisionOutcome
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphFunctionObject
    (
        name, runTime, dict, "outcome",
        {
            "satelliteMassFraction", "minSatelliteParticles",
            "mixingThreshold", "penetrationThreshold", "reflexiveMaxB",
            "minMassInMesh"
        }
    ),
    classifier_(dict),
    everTouched_(false),
    everMerged_(false),
    touchTime_(-1),
    mergeTime_(-1),
    last_{"none", collisionRegime::counts(), 0, 0, 0, 1, runTime.value()},
    decided_(last_),
    minMassInMesh_(dict.getOrDefault<scalar>("minMassInMesh", 0.95))
{
    if (minMassInMesh_ <= 0 || minMassInMesh_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minMassInMesh' in " << dict.name()
            << " must be in (0, 1], but is " << minMassInMesh_ << nl
            << exit(FatalIOError);
    }
    writeColumns
    (
        "Time nClusters nDrops nSatellites nStrays mixing0 mixing1 "
        "regime a1 b1 c1 massFraction1 pCentre1 penetration axialExtent "
        "radialExtent"
    );
}


bool Foam::functionObjects::collisionOutcome::execute()
{
    const sphCloudObject& obj = cloud();
    if (!obj.gather())
    {
        return true;
    }
    const sphSystem& sph = obj.system();
    const sphParticles& c = obj.cloud();
    const collisionParameters& par = obj.parameters();
    const clusterAnalysis& ca = obj.clusters();
    const List<sphCluster>& clusters = ca.clusters();
    const scalar t = time_.value();
    analysis& a = last_;
    a.time = t;
    a.massFraction = sum(c.mass)/max(sum(par.dropMass), VSMALL);
    if (clusters.empty())
    {
        // Every particle has left the mesh: nothing left to classify
        a.regime = "none";
        a.counts = collisionRegime::counts();
        return true;
    }

    // Mixing: particles of drop 0 on the side of drop 1, and vice versa.
    // Penetration: how far the drops' centres of mass have approached,
    // which needs no particle to cross the plane (two equal drops on
    // mirror lattices keep every particle on its own side)
    label n0 = 0, n1 = 0, cross0 = 0, cross1 = 0;
    forAll(c.x, i)
    {
        const scalar s = par.planeDistance(c.x[i], t);
        if (c.dropId[i] == 0)
        {
            ++n0;
            cross0 += (s > 0);
        }
        else if (c.dropId[i] == 1)
        {
            ++n1;
            cross1 += (s < 0);
        }
    }
    a.mixing0 = n0 ? scalar(cross0)/n0 : 0;
    a.mixing1 = n1 ? scalar(cross1)/n1 : 0;
    a.penetration = collisionRegime::penetration
    (
        c.x, c.mass, c.dropId, 0.5*(par.dSmall + par.dLarge)
    );

    bool touching = false;
    for (const sphCluster& cl : clusters)
    {
        touching = touching || cl.nDropsIn() >= 2;
    }
    if (touching && !everTouched_)
    {
        everTouched_ = true;
        touchTime_ = t;
    }
    if
    (
        touching && !everMerged_
     && classifier_.merged(min(a.mixing0, a.mixing1), a.penetration)
    )
    {
        everMerged_ = true;
        mergeTime_ = t;
    }

    const scalar smallest = min(par.dropMass);
    a.counts = classifier_.count(clusters, smallest);
    a.regime = collisionRegime::names
    [
        classifier_.classify
        (
            clusters,
            smallest,
            min(a.mixing0, a.mixing1),
            a.penetration,
            everMerged_,
            everTouched_,
            par.impactParameter,
            par.axis
        )
    ];
    if (a.massFraction >= minMassInMesh_)
    {
        decided_ = a;
    }

    // Centre pressure of the largest drop, while it is one body
    const scalarField p(obj.pressure());
    const scalar pc = dropPressure::centrePressure
    (
        c, p, sph.kernel(), ca.clusterOf(), 0, clusters[0].centre
    );
    if (clusters[0].nDropsIn() >= 2 || par.dropMass.size() == 1)
    {
        pCentreTimes_.append(t);
        pCentres_.append(pc);
        radii_.append(dropPressure::clusterRadius(c, ca.clusterOf(), 0));
    }

    // Extents of the liquid in major drops, as sphVofCompare measures the
    // VOF side: along the collision axis, and twice the largest distance
    // from the parallel axis through their centroid, each plus one spacing
    const vector& e = par.axis;
    const labelList& clusterOf = ca.clusterOf();
    scalar lo = GREAT, hi = -GREAT, mMajor = 0;
    vector mx = Zero;
    forAll(c.x, i)
    {
        if (classifier_.isDrop(clusters[clusterOf[i]], smallest))
        {
            lo = min(lo, c.x[i] & e);
            hi = max(hi, c.x[i] & e);
            mMajor += c.mass[i];
            mx += c.mass[i]*c.x[i];
        }
    }
    scalar axial = 0, radial = 0;
    if (mMajor > 0)
    {
        const point centroid(mx/mMajor);
        scalar r2 = 0;
        forAll(c.x, i)
        {
            if (classifier_.isDrop(clusters[clusterOf[i]], smallest))
            {
                const vector d(c.x[i] - centroid);
                r2 = max(r2, magSqr(d - (d & e)*e));
            }
        }
        axial = hi - lo + obj.drops().dx();
        radial = 2*Foam::sqrt(r2) + obj.drops().dx();
    }

    const sphCluster& big = clusters[0];
    file()
        << t << tab << clusters.size() << tab << a.counts.nDrops << tab
        << a.counts.nSatellites << tab << a.counts.nStrays << tab
        << a.mixing0 << tab << a.mixing1 << tab << a.regime << tab
        << big.semiAxes.x() << tab << big.semiAxes.y() << tab
        << big.semiAxes.z() << tab << big.mass/sum(par.dropMass) << tab
        << pc << tab << a.penetration << tab << axial << tab << radial
        << endl;

    Log << type() << " " << name() << ": " << a.regime << ", "
        << a.counts.nDrops << " drops, " << a.counts.nSatellites
        << " satellites, mixing " << a.mixing0 << " " << a.mixing1
        << ", penetration " << a.penetration << endl;

    return true;
}


void Foam::functionObjects::collisionOutcome::writeSummary() const
{
    // The master alone analyses a parallel run's gathered cloud
    if (!Pstream::master())
    {
        return;
    }
    const sphCloudObject& obj = cloud();
    const sphSystem& sph = obj.system();
    const collisionParameters& par = obj.parameters();
    const scalar rho0 = sph.eos().rho0();
    const analysis& d = decided_;

    // Time average of the centre pressure over the last half of the samples
    scalar pc = 0, R = 0;
    const label nS = pCentres_.size();
    if (nS)
    {
        label k0 = nS/2;
        for (label k = k0; k < nS; ++k)
        {
            pc += pCentres_[k];
            R += radii_[k];
        }
        pc /= (nS - k0);
        R /= (nS - k0);
    }
    const scalar sigma = max(pc, 0)*R/2;       // Young-Laplace, 3D
    const scalar sigmaPaper = max(pc, 0)*R;    // the paper's eq. (21)
    // We and Oh with the model's sigma if it has one, else the measured one
    const scalar sigmaModel = sph.sigma();
    const scalar sigmaWe = sigmaModel > 0 ? sigmaModel : sigma;
    const scalar mu = sph.effectiveMu();
    const scalar muLaminar = sph.mu();

    // -1 marks a number that the run cannot define (no positive Laplace
    // pressure, or no viscosity)
    auto defined = [](const bool ok, const scalar value)
    {
        if (!ok)
        {
            return word("-1;   // undefined");
        }
        OStringStream oss;
        oss.precision(8);
        oss << value << ';';
        return word(oss.str());
    };

    mkDir(outputDir());
    OFstream os(outputDir()/"outcome");
    os.precision(8);
    IOobject::writeBanner(os);
    os  << "FoamFile" << nl << "{" << nl
        << "    version     2.0;" << nl
        << "    format      ascii;" << nl
        << "    class       dictionary;" << nl
        << "    object      outcome;" << nl
        << "}" << nl;
    IOobject::writeDivider(os);
    os  << nl
        << "// Collision outcome of sphDropletFoam at t = " << last_.time
        << " s" << nl << nl
        << "regime              " << d.regime << ";" << nl
        << "regimeTime          " << d.time << ";"
        << "   // the last analysis with massInMesh >= " << minMassInMesh_
        << nl
        << "time                " << last_.time << ";" << nl
        << "finalRegime         " << last_.regime << ";   // at time" << nl
        << "massInMesh          " << last_.massFraction << ";"
        << "   // at time, of the initial mass; the rest left the mesh" << nl
        << "massInMeshAtRegime  " << d.massFraction << ";" << nl
        << "nDrops              " << d.counts.nDrops << ";" << nl
        << "nSatellites         " << d.counts.nSatellites << ";" << nl
        << "nStrays             " << d.counts.nStrays << ";" << nl
        << "mixingIndex         " << 0.5*(d.mixing0 + d.mixing1) << ";" << nl
        << "mixingIndexDrops    (" << d.mixing0 << " " << d.mixing1 << ");"
        << nl
        << "penetration         " << d.penetration << ";"
        << "   // 1 - (distance of the drops' centres)/(R1 + R2)" << nl
        << "touchTime           " << touchTime_ << ";" << nl
        << "mergeTime           " << mergeTime_ << ";" << nl
        << "sigma               " << sph.sigma() << ";"
        << "   // of the surface-tension model (0: none)" << nl
        << "relativeVelocity    " << par.relativeVelocity << ";" << nl
        << "diameter            " << par.dSmall << ";" << nl
        << "impactParameter     " << par.impactParameter << ";" << nl
        << "sizeRatio           " << par.sizeRatio << ";" << nl
        << "pCentre             " << pc << ";" << nl
        << "dropRadius          " << R << ";" << nl
        << "sigmaLaplace        " << sigma << ";"
        << "   // Young-Laplace: pCentre = 2 sigma/R" << nl
        << "sigmaPaper          " << sigmaPaper << ";"
        << "   // paper's eq. (21): pCentre = sigma/R" << nl
        << "weberNumber         "
        << defined(sigmaModel > 0 || sigma > 0, par.weber(rho0, sigmaWe))
        << "   // with " << (sigmaModel > 0 ? "sigma" : "sigmaLaplace") << nl
        << "expectedRegime      "
        << (
               sigmaModel > 0 || sigma > 0
             ? ashgrizPoo::expectedRegimeName
               (
                   par.weber(rho0, sigmaWe), par.impactParameter,
                   par.sizeRatio
               )
             : word("undefined")
           )
        << ";   // Ashgriz & Poo (1990) at weberNumber" << nl
        << "weberNumberLaplace  " << defined(sigma > 0, par.weber(rho0, sigma))
        << nl
        << "weberNumberPaper    "
        << defined(sigma > 0, par.weber(rho0, sigmaPaper)) << nl
        << "viscosity           " << mu << ";"
        << "   // laminar + equivalent of the artificial viscosity" << nl
        << "reynoldsNumber      " << defined(mu > 0, par.reynolds(rho0, mu))
        << nl
        << "ohnesorgeNumber     "
        << defined
           (
               (sigmaModel > 0 || sigma > 0) && mu > 0,
               par.ohnesorge(rho0, mu, sigmaWe)
           )
        << "   // with viscosity" << nl
        << "laminarViscosity    " << muLaminar << ";"
        << "   // of the viscosity model (0: none)" << nl
        << "viscosityRatio      "
        << defined(muLaminar > 0, muLaminar > 0 ? mu/muLaminar : 0)
        << "   // viscosity/laminarViscosity" << nl
        << "ohnesorgeNumberLaminar "
        << defined
           (
               (sigmaModel > 0 || sigma > 0) && muLaminar > 0,
               par.ohnesorge(rho0, muLaminar, sigmaWe)
           )
        << "   // with laminarViscosity: the liquid's" << nl << nl;
    IOobject::writeEndDivider(os);
}


bool Foam::functionObjects::collisionOutcome::write()
{
    writeSummary();
    return true;
}


bool Foam::functionObjects::collisionOutcome::end()
{
    // Time executes the function objects once more before end()
    writeSummary();
    if (last_.massFraction < minMassInMesh_)
    {
        Info<< type() << " " << name() << ": only "
            << 100*last_.massFraction << "% of the mass is in the mesh at t = "
            << last_.time << " s (" << last_.regime << "); the regime "
            << decided_.regime << " is that of t = " << decided_.time
            << " s, the last time with at least " << 100*minMassInMesh_
            << "%" << endl;
    }
    return true;
}
