/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Application
    sphBenchmark

Description
    Google Benchmark of one full time step of the paper's formulation
    (cubic B-spline, h = 1.3 dx, Colagrossi-Landrini continuity, MLS
    re-initialisation every 20 steps, XSPH, artificial viscosity, internal
    energy, Mie-Grueneisen EOS) on a cube of fluid, and on the
    headOnCoalescence tutorial's two drops.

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
#include "IStringStream.H"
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
    const scalar R = 15e-6;
    const label nMax = label(R/dx) + 2;
    DynamicList<point> pts;
    DynamicList<scalar> r2;
    for (label i = -nMax; i <= nMax; ++i)
    for (label j = -nMax; j <= nMax; ++j)
    for (label l = -nMax; l <= nMax; ++l)
    {
        pts.append(dx*vector(i, j, l));
        r2.append(magSqr(pts.last()));
    }
    labelList order;
    sortedOrder(r2, order);

    const label nDrop = 4700;
    sphParticles cloud;
    cloud.setSize(2*nDrop);
    for (label d = 0; d < 2; ++d)
    {
        const vector centre((d ? 1 : -1)*16.5e-6, 0, 0);
        for (label k = 0; k < nDrop; ++k)
        {
            const label i = d*nDrop + k;
            cloud.x[i] = centre + pts[order[k]];
            cloud.U[i] = vector(d ? -1 : 1, 0, 0);
            cloud.rho[i] = rho0;
            cloud.mass[i] = rho0*pow3(dx);
            cloud.dropId[i] = d;
            cloud.origId[i] = i;
        }
    }
    return cloud;
}


void runSteps(benchmark::State& state, sphParticles&& cloud)
{
    omp_set_num_threads(state.range(1));
    const label n = cloud.size();

    const double memBefore = residentBytes();

    IStringStream is(sphPropertiesText);
    const dictionary dict(is);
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


void BM_cubeStep(benchmark::State& state)
{
    runSteps(state, cube(state.range(0)));
}


void BM_headOnCoalescenceStep(benchmark::State& state)
{
    runSteps(state, twoDrops());
}

} // End anonymous namespace


// Cubes of 22^3 = 1.06e4, 47^3 = 1.04e5 and 100^3 = 1e6 particles, on 1 and
// 2 threads; wall time (the steps run on several threads)
BENCHMARK(BM_cubeStep)
    ->ArgsProduct({{22, 47, 100}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK(BM_headOnCoalescenceStep)
    ->ArgsProduct({{0}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);


int main(int argc, char** argv)
{
    // Quiet model construction
    Foam::messageStream::level = 0;
    ::benchmark::Initialize(&argc, argv);
    ::benchmark::RunSpecifiedBenchmarks();
    ::benchmark::Shutdown();
    return 0;
}
