#include "sphHistory.H"
#include "OSspecific.H"
#include "PstreamReduceOps.H"

Foam::sphHistory::sphHistory(const Time& runTime)
:
    runTime_(runTime)
{
    if (!Pstream::master())
    {
        return;
    }
    const fileName base(runTime.globalPath()/"postProcessing");
    const word start(runTime.timeName());

    mkDir(base/"energy"/start);
    mkDir(base/"conservation"/start);

    energyFile_.reset(new OFstream(base/"energy"/start/"energy.dat"));
    conservationFile_.reset
    (
        new OFstream(base/"conservation"/start/"conservation.dat")
    );

    energyFile_().precision(12);
    conservationFile_().precision(17);

    energyFile_()
        << "# Energy of the cloud [J]" << nl
        << "# total = kinetic + internal + surface; surface: the energy of"
        << " a surface tension that has one (pairwiseForce, areaEnergy,"
        << " colourVariation; 0 for the others)" << nl
        << "# Time" << tab << "kinetic" << tab << "internal" << tab
        << "total" << tab << "surface" << endl;
    conservationFile_()
        << "# Conservation: mass [kg], linear momentum [kg m/s]" << nl
        << "# Time" << tab << "mass" << tab << "momentum_x" << tab
        << "momentum_y" << tab << "momentum_z" << tab << "nParticles"
        << endl;
}


void Foam::sphHistory::write
(
    const sphParticles& cloud,
    const scalar surfaceEnergy
)
{
    // Sums over the processors of a parallel run, written by the master
    const scalar ke = returnReduce(cloud.kineticEnergy(), sumOp<scalar>());
    const scalar ie = returnReduce(cloud.internalEnergy(), sumOp<scalar>());
    const vector mom = returnReduce(cloud.momentum(), sumOp<vector>());
    const scalar mass = returnReduce(cloud.totalMass(), sumOp<scalar>());
    const label n = returnReduce(cloud.size(), sumOp<label>());
    const scalar es = returnReduce(surfaceEnergy, sumOp<scalar>());
    if (!Pstream::master())
    {
        return;
    }

    energyFile_()
        << runTime_.value() << tab << ke << tab << ie << tab << ke + ie + es
        << tab << es << endl;
    conservationFile_()
        << runTime_.value() << tab << mass << tab
        << mom.x() << tab << mom.y() << tab << mom.z() << tab
        << n << endl;
}
