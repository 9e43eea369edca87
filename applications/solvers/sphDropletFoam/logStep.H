// The energy and conservation histories, and the step's line in the log
history.write(sph.cloud(), sph.surfaceEnergy());

const scalar elapsed =
    std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - wallStart
    ).count();
const scalar done =
    (runTime.value() - startTime)/max(endTime - startTime, SMALL);
const scalar left =
    done > 0 ? elapsed*(1 - done)/done : 0;

Info<< "Time = " << runTime.timeName() << nl << nl
    << "deltaT = " << runTime.deltaTValue()
    << "  step = " << sph.stepIndex()
    << "  nParticles = " << returnReduce(sph.cloud().size(), sumOp<label>())
    << "  kineticEnergy = "
    << returnReduce(sph.cloud().kineticEnergy(), sumOp<scalar>()) << " J"
    << nl
    << "Progress = " << 100*done << " %"
    << "  estimated time left = " << left << " s" << nl
    << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
    << "  ClockTime = " << runTime.elapsedClockTime() << " s"
    << nl << endl;
