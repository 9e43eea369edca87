/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Application
    sphBenchmark

Description
    Google Benchmark of one full time step, in the configurations users
    run, each on cubes of fluid and on the headOnCoalescence tutorial's two
    drops:
      paper           the paper's formulation (cubic B-spline, h = 1.3 dx,
                      Colagrossi-Landrini continuity, MLS every 20 steps,
                      XSPH, artificial viscosity, internal energy,
                      Mie-Grueneisen EOS)
      tutorial        the headOnCoalescence tutorial's sphProperties as
                      shipped (csf, Morris viscosity, Tait)
      tutorialNoSurfaceForce  the same with surface tension and laminar
                      viscosity off (artificial viscosity only): the
                      reference of the tutorial's cost
      staticDrop      the staticDrop validation case's sphProperties (csf
                      with depthCorrection, particle shifting, Morris, Tait)
      staticDropPairwise  the same with the pairwiseForce surface force
                      (the inviscidDrop case's force; that case itself has
                      no dissipation and runs away on the random velocity
                      field of the cubes), c0 200 m/s, so that its pressure
                      offset (3.3 sigma/dx) is 0.004 rho0 c0^2 at the
                      benchmark's spacing
      colourVariation the staticDrop case with colourVariation, no
                      shifting and no density re-initialisation (as the
                      validation README runs it); colourVariationWendland
                      the same with Wendland C2 at h/dx 2 (1e4 cube and
                      the two drops only)
      collision       collisionCase's template (what a generated collision
                      case runs: colourVariation, Wendland C2 at h/dx 2,
                      Morris, no MLS, no XSPH); collisionNoSurfaceForce
                      the same without surface tension and viscosity
    The tutorials' dictionaries are read from $SPH_PROJECT_DIR/tutorials,
    so the figures follow the files.

    Counters:
      pairs/s        pair interactions per second: pairs inside the support
                     visited by all loops of a step (a gather loop visits
                     each pair from both sides, and each visit is a full
                     evaluation)
      ns/particle    wall time per particle and step
      B/particle     resident memory added by the cloud and its solver,
                     per particle (measured from /proc/self/statm)

    Usage:
        sphBenchmark [--benchmark_filter=...]   (OMP_NUM_THREADS is ignored:
                                                 each case runs on 1 and 2
                                                 threads)

\*---------------------------------------------------------------------------*/

#include "sphSystem.H"
#include "dropletSet.H"
#include "candidateFilter.H"
#include "IStringStream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include "error.H"

#include <benchmark/benchmark.h>
#include <omp.h>
#include <fstream>
#include <unistd.h>

using namespace Foam;

namespace
{

const scalar dx = 1.4422e-6;    // the tutorial's spacing (4700 per drop)
const scalar rho0 = 1000;

const char* sphPropertiesText =
    "kernel cubicBSpline; hByDx 1.3; densityTreatment continuity;"
    " densityReinitialisation { model MLS; interval 20; }"
    " XSPH { epsilon 0.5; } artificialViscosity { alpha 0.1; beta 0; }"
    " internalEnergy true;"
    " equationOfState { model MieGruneisen; rho0 1000; A1 2.2e9;"
    " A2 9.54e9; A3 1.46e10; C1 2.2e9; C2 0; }";


//- A case's sphProperties, the case relative to $SPH_PROJECT_DIR
dictionary caseDict(const std::string& relPath)
{
    const fileName path
    (
        getEnv("SPH_PROJECT_DIR")/relPath/"constant/sphProperties"
    );
    IFstream is(path);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read " << path << " (set SPH_PROJECT_DIR by"
            << " sourcing etc/bashrc)" << exit(FatalError);
    }
    return dictionary(is);
}


//- The sphProperties of a tutorial, relative to $SPH_PROJECT_DIR/tutorials
dictionary tutorialDict(const std::string& relPath)
{
    return caseDict("tutorials/sphDropletFoam/" + relPath);
}


//- The surface tension and the laminar viscosity switched off
void removeSurfaceForce(dictionary& dict)
{
    dictionary none;
    none.add("model", word("none"));
    dict.set("surfaceTension", none);
    dict.set("viscosity", none);
}


//- dict with its surface tension replaced by the given model at the
//  case's own sigma (the model's other entries at their defaults)
void setSurfaceTension(dictionary& dict, const word& model)
{
    dictionary st;
    st.add("model", model);
    st.add("sigma", dict.subDict("surfaceTension").get<scalar>("sigma"));
    dict.set("surfaceTension", st);
}


//- The configuration of the given name
dictionary configuration(const std::string& name)
{
    if (name == "paper")
    {
        IStringStream is(sphPropertiesText);
        return dictionary(is);
    }
    if (name == "tutorial" || name == "tutorialNoSurfaceForce")
    {
        dictionary dict(tutorialDict("headOnCoalescence"));
        if (name == "tutorialNoSurfaceForce")
        {
            removeSurfaceForce(dict);
        }
        return dict;
    }
    if (name == "collision" || name == "collisionNoSurfaceForce")
    {
        // What collisionCase generates: its template's models
        dictionary dict
        (
            caseDict
            (
                "applications/utilities/preProcessing/collisionCase"
                "/templates/sph"
            )
        );
        if (name == "collisionNoSurfaceForce")
        {
            removeSurfaceForce(dict);
        }
        return dict;
    }
    if (name == "staticDrop" || name == "staticDropPairwise")
    {
        dictionary dict(tutorialDict("validation/staticDrop"));
        if (name == "staticDropPairwise")
        {
            setSurfaceTension(dict, "pairwiseForce");
            dict.subDict("equationOfState").set("c0", 200.0);
        }
        return dict;
    }
    if (name == "colourVariation" || name == "colourVariationWendland")
    {
        // The staticDrop case as the validation README runs colourVariation:
        // no shifting, no density re-initialisation
        dictionary dict(tutorialDict("validation/staticDrop"));
        setSurfaceTension(dict, "colourVariation");
        dict.remove("particleShifting");
        dictionary none;
        none.add("model", word("none"));
        none.add("interval", 0);
        dict.set("densityReinitialisation", none);
        if (name == "colourVariationWendland")
        {
            dict.set("kernel", word("wendlandC2"));
            dict.set("hByDx", 2.0);
        }
        return dict;
    }
    FatalErrorInFunction
        << "Unknown configuration " << name << exit(FatalError);
    return dictionary();
}


//- Resident memory [bytes]
double residentBytes()
{
    std::ifstream statm("/proc/self/statm");
    double pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident*sysconf(_SC_PAGESIZE);
}


//- Cube of nSide^3 particles with a small random velocity, so that the
//  density and the pressure vary as in a flow
sphParticles cube(const label nSide)
{
    sphParticles cloud(sphParticles::cube(nSide, dx, rho0));
    Random rnd(1234);
    forAll(cloud.U, k)
    {
        cloud.U[k] = 0.5*(rnd.sample01<vector>() - vector::uniform(0.5));
    }
    return cloud;
}


//- The tutorial's two drops of 4700 particles at +-1 m/s
sphParticles twoDrops()
{
    const label nDrop = 4700;
    const vectorField pts
    (
        dropletSet::latticePoints(vector::uniform(15e-6), dx, nDrop)
    );
    sphParticles cloud;
    cloud.setSize(2*nDrop);
    for (label d = 0; d < 2; ++d)
    {
        const vector centre((d ? 1 : -1)*16.5e-6, 0, 0);
        for (label k = 0; k < nDrop; ++k)
        {
            const label i = d*nDrop + k;
            cloud.x[i] = centre + pts[k];
            cloud.U[i] = vector(d ? -1 : 1, 0, 0);
            cloud.rho[i] = rho0;
            cloud.mass[i] = rho0*pow3(dx);
            cloud.dropId[i] = d;
            cloud.origId[i] = i;
        }
    }
    return cloud;
}


void runSteps
(
    benchmark::State& state,
    const std::string& config,
    sphParticles&& cloud
)
{
    omp_set_num_threads(state.range(1));
    const label n = cloud.size();

    const double memBefore = residentBytes();

    const dictionary dict(configuration(config));
    sphSystem sph
    (
        dict,
        std::move(cloud),
        dx,
        boundBox(vector::uniform(-1), vector::uniform(1))
    );
    sph.start();
    const scalar dt = sph.stableDeltaT(0.3);

    // Warm up: one re-initialisation cycle
    for (label s = 0; s < 20; ++s)
    {
        sph.evolve(dt);
    }
    const double memAfter = residentBytes();

    double pairs = 0;
    for (auto _ : state)
    {
        sph.evolve(dt);
        pairs += sph.nPairs();
    }

    state.counters["particles"] = n;
    state.counters["pairs/s"] =
        benchmark::Counter(pairs, benchmark::Counter::kIsRate);
    state.counters["ns/particle"] = benchmark::Counter
    (
        1e-9*n*state.iterations(),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert
    );
    state.counters["pairs/particle"] = pairs/(n*double(state.iterations()));
    state.counters["B/particle"] = (memAfter - memBefore)/n;
    state.counters["threads"] = state.range(1);
}


void BM_cubeStep(benchmark::State& state, const std::string& config)
{
    runSteps(state, config, cube(state.range(0)));
}


void BM_headOnCoalescenceStep
(
    benchmark::State& state,
    const std::string& config
)
{
    runSteps(state, config, twoDrops());
}

} // End anonymous namespace


// Cubes of 22^3 = 1.06e4, 47^3 = 1.04e5 and 100^3 = 1e6 particles and the
// two drops, on 1 and 2 threads, for each configuration; wall time (the
// steps run on several threads). Names: BM_<geometry>/<configuration>/...
#define SPH_BENCHMARKS_ON(config, ...)                                        \
    BENCHMARK_CAPTURE(BM_cubeStep, config, #config)                           \
        ->ArgsProduct({{__VA_ARGS__}, {1, 2}})                                \
        ->Unit(benchmark::kMillisecond)                                       \
        ->UseRealTime()                                                       \
        ->MinTime(2.0);                                                       \
    BENCHMARK_CAPTURE(BM_headOnCoalescenceStep, config, #config)              \
        ->ArgsProduct({{0}, {1, 2}})                                          \
        ->Unit(benchmark::kMillisecond)                                       \
        ->UseRealTime()                                                       \
        ->MinTime(2.0)
#define SPH_BENCHMARKS(config) SPH_BENCHMARKS_ON(config, 22, 47, 100)

SPH_BENCHMARKS(paper);
SPH_BENCHMARKS(tutorial);
SPH_BENCHMARKS(tutorialNoSurfaceForce);
SPH_BENCHMARKS(staticDrop);
SPH_BENCHMARKS(staticDropPairwise);

// The grid surface force costs many times a pair loop: the small cube and
// the two drops only
SPH_BENCHMARKS_ON(colourVariation, 22);
SPH_BENCHMARKS_ON(colourVariationWendland, 22);
SPH_BENCHMARKS_ON(collision, 22);
SPH_BENCHMARKS_ON(collisionNoSurfaceForce, 22);


int main(int argc, char** argv)
{
    // Quiet model construction
    Foam::messageStream::level = 0;
    ::benchmark::AddCustomContext
    (
        "neighbour filter", Foam::candidateFilter::selectedName()
    );
    ::benchmark::Initialize(&argc, argv);
    ::benchmark::RunSpecifiedBenchmarks();
    ::benchmark::Shutdown();
    return 0;
}
