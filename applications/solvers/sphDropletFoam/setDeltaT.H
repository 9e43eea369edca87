// Adaptive time step: the stable step of the SPH system, grown by at most
// 20% a step (the first at most controlDict's deltaT), then shortened so
// that an integer number of steps reaches the next write time (multiples of
// writeInterval) and endTime. It depends only on the time, the last step and
// the state, so a restart takes the same steps as an uninterrupted run.
if (adjustTimeStep)
{
    const scalar t = runTime.value();
    scalar dt = min
    (
        min
        (
            returnReduce(sph.stableDeltaT(maxCo), minOp<scalar>()),
            (sph.stepIndex() > startStep || restarting ? 1.2 : 1.0)
           *runTime.deltaTValue()
        ),
        maxDeltaT
    );

    scalar timeToNext = endTime - t;
    if (adjustableWrite)
    {
        const scalar nextWrite =
            (std::floor(t/writeInterval + 1e-9) + 1)*writeInterval;
        timeToNext = min(timeToNext, nextWrite - t);
    }
    if (timeToNext > 0)
    {
        const scalar nSteps = std::ceil(timeToNext/dt*(1 - 1e-12));
        dt = timeToNext/max(nSteps, scalar(1));
    }

    runTime.setDeltaT(dt, false);
}
