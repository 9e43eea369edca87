/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Application
    sphDropletFoam

Description
    3D Lagrangian SPH solver for collisions of liquid drops in vacuum, after
    Acevedo-Malave & Garcia-Sucre (2011): cubic B-spline kernel,
    Colagrossi-Landrini continuity or number-density SPH, density
    re-initialisation, XSPH, stress-tensor momentum, internal energy and a
    Mie-Grueneisen (or Tait) equation of state.

    Input: system/controlDict (endTime, deltaT, writeControl, writeInterval,
    adjustTimeStep, maxCo, maxDeltaT), constant/sphProperties,
    constant/dropletProperties and the background mesh constant/polyMesh,
    which bounds the domain.

    In parallel (decomposePar, mpirun -np N sphDropletFoam -parallel) each
    processor owns the particles in its cells (sphDecomposition).

    Output at each write time: the lagrangian cloud
    <time>/lagrangian/sphCloud, VTK/sphCloud_<time>.vtp with VTK/sphCloud.pvd,
    and the histories postProcessing/energy and postProcessing/conservation.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "IOdictionary.H"
#include "sigFpe.H"

#include "sphSystem.H"
#include "candidateFilter.H"
#include "dropletSet.H"
#include "sphCloudIO.H"
#include "sphVTKWriter.H"
#include "sphHistory.H"
#include "sphCloudObject.H"
#include "sphRunawayGuard.H"
#include "sphAtomicWrite.H"
#include "sphDecomposition.H"

#include <omp.h>
#include <chrono>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "SPH solver for collisions of liquid drops in vacuum"
    );
    argList::addOption
    (
        "threads",
        "N",
        "Number of threads (default: OMP_NUM_THREADS or all cores)"
    );

    #include "setRootCase.H"

    // While the input is read, a number beyond the range of a double reads
    // as Inf, which the checks name with its entry, instead of trapping in
    // OpenFOAM's tokenizer with a stack trace
    const bool trapFpe = sigFpe::requested();
    sigFpe::unset();

    #include "createTime.H"
    #include "createPolyMesh.H"

    if (args.found("threads"))
    {
        omp_set_num_threads(args.get<label>("threads"));
    }
    Info<< "Threads: " << omp_get_max_threads()
        << ", neighbour filter: " << candidateFilter::selectedName() << nl
        << endl;

    #include "createFields.H"

    if (trapFpe)
    {
        sigFpe::set();
    }

    // A restart from a corrupt state stops here, before anything is written
    const sphRunawayGuard guard(runTime, sphProperties, sph, maxCo);
    guard.check(sph);

    // The function objects are made (and their entries checked) now, not at
    // the first step, so that a bad entry stops the run before any output
    runTime.functionObjects().read();

    // Nothing was written so far: from here on the run writes its results
    sphTools::removeStaleStaging(runTime);
    sphHistory history(runTime);
    history.write(sph.cloud(), sph.surfaceEnergy());
    if (!restarting)
    {
        const sphParticles all(decomposition.gather(sph.cloud(), sph.pressure()));
        vtkWriter.write(all, all.p);
    }

    const scalar startTime = runTime.value();
    const auto wallStart = std::chrono::steady_clock::now();
    const scalar endTime = runTime.endTime().value();
    const label startStep = sph.stepIndex();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "setDeltaT.H"

        ++runTime;

        // Kick-drift-kick leapfrog
        const scalar dt = runTime.deltaTValue();
        sph.kick(0.5*dt);           // U, e, rho: half a step, the last rates
        sph.drift(dt);              // x: a step with the XSPH velocity
        decomposition.exchange(sph.cloud(), sph.haloWidth());
                                    // parallel: to the new owner; halo in
        sph.searchNeighbours();     // leave the domain, bin and sort
        sph.computeRates(0.5*dt);   // rates of the end-of-step prediction
        sph.shiftParticles();       // particle shifting of those rates
        sph.kick(0.5*dt);           // U, e, rho: the second half
        sph.endStep();              // density re-initialisation when due
        sph.dropHalo();             // parallel: halo out

        // A runaway stops before this state reaches a file
        guard.check(sph);

        const bool writing = runTime.writeTime();
        const bool logging =
            writing || (sph.stepIndex() % logInterval == 0) || runTime.value() >= endTime - 0.5*runTime.deltaTValue();

        if (writing)
        {
            #include "writeFields.H"
        }

        if (logging)
        {
            #include "logStep.H"
        }
    }

    Info<< "Particles removed: "
        << returnReduce(sph.nRemoved(), sumOp<label>())
        << " (mass " << returnReduce(sph.massRemoved(), sumOp<scalar>())
        << " kg)" << nl;
    Info<< "End\n" << endl;

    return 0;
}
