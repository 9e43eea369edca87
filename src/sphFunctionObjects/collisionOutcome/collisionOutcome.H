/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::functionObjects::collisionOutcome

Description
    The outcome of a binary drop collision, measured on the SPH cloud:
      - connected clusters of particles (linked within the kernel support),
        each with mass, centre, velocity and principal semi-axes;
      - the mixing (penetration) index: the fraction of each drop's
        particles that have crossed the initial contact plane (which moves
        with the centre of mass);
      - the penetration: 1 - d/(R1 + R2), d the distance between the
        centres of mass of the two drops' particles: 0 for drops that just
        touch, about 0.16 for a doublet with a flat contact, 0.53 for two
        equal drops merged into one sphere (each a hemisphere);
      - the regime (Foam::collisionRegime: coalescence, flocculation,
        fragmentation, bouncing, reflexive or stretching separation).

    Output:
      - postProcessing/<name>/<startTime>/outcome.dat, a time history,
        with the extents of the liquid in major drops along the collision
        axis and across it (twice the largest distance from the parallel
        axis through their centroid), each plus one particle spacing;
      - postProcessing/<name>/<startTime>/outcome, a summary dictionary that
        foamDictionary reads (rewritten at each write time and at the end):
        regime, expectedRegime (Foam::ashgrizPoo at weberNumber), nDrops,
        nSatellites, weberNumber, reynoldsNumber,
        ohnesorgeNumber, impactParameter, sizeRatio, sigmaLaplace, pCentre,
        mixingIndex, and more; ohnesorgeNumberLaminar beside ohnesorgeNumber
        is that of the laminar viscosity alone, and viscosityRatio the
        effective over the laminar viscosity.

    sigmaLaplace is measured as in the paper, from the pressure at the
    centre of the largest drop, with Young-Laplace in 3D (Delta p = 2
    sigma/R); sigmaPaper with the paper's eq. (21) (Delta p = sigma/R),
    which halves We (weberNumberLaplace, weberNumberPaper). weberNumber and
    ohnesorgeNumber use the sigma of the surface-tension model when there
    is one (entry sigma), else sigmaLaplace. Since the measured sigma comes
    from the cloud itself, it is the time average of the centre pressure
    over the last half of the executions that found one body.
    reynoldsNumber uses the laminar viscosity plus the equivalent of the
    artificial viscosity, mu + rho0 alpha c0 h/10.

    \verbatim
    collisionOutcome
    {
        type            collisionOutcome;
        libs            (sphFunctionObjects);
        executeControl  timeStep;
        executeInterval 50;
        writeControl    writeTime;

        // Regime thresholds (optional; these are the defaults)
        satelliteMassFraction   0.1;
        minSatelliteParticles   2;
        mixingThreshold         0.02;
        penetrationThreshold    0.3;
        reflexiveMaxB           0.3;

        // The regime is that of the last execution with at least this
        // fraction of the initial mass in the mesh (optional)
        minMassInMesh           0.95;
    }
    \endverbatim

    The summary's regime, regimeTime, nDrops, mixing and penetration are
    those of that execution, so drops that fly out of the mesh after they
    separate keep the regime they separated in; finalRegime and
    massInMesh are those of the last execution.

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_collisionOutcome_H
#define functionObjects_collisionOutcome_H

#include "sphFunctionObject.H"
#include "collisionRegime.H"
#include "DynamicList.H"

namespace Foam
{
namespace functionObjects
{

class collisionOutcome
:
    public sphFunctionObject
{
    collisionRegime classifier_;

    // State of the run

        bool everTouched_;
        bool everMerged_;
        scalar touchTime_;
        scalar mergeTime_;

        //- Centre pressures and times while the drops form one body
        DynamicList<scalar> pCentreTimes_;
        DynamicList<scalar> pCentres_;
        DynamicList<scalar> radii_;

        //- One analysis: the regime and what it rests on
        struct analysis
        {
            word regime;
            collisionRegime::counts counts;
            scalar mixing0, mixing1;
            scalar penetration;
            scalar massFraction;
            scalar time;
        };

        //- The latest analysis
        analysis last_;

        //- The latest analysis with at least minMassInMesh of the mass in
        //  the mesh: the one the summary reports
        analysis decided_;

        scalar minMassInMesh_;

    //- Write the summary dictionary
    void writeSummary() const;


public:

    TypeName("collisionOutcome");

    collisionOutcome
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~collisionOutcome() = default;

    virtual bool execute();

    virtual bool write();

    virtual bool end();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
