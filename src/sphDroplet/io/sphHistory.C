#include "sphHistory.H"
#include "OSspecific.H"

Foam::sphHistory::sphHistory(const Time& runTime)
:
    runTime_(runTime)
{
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
        << "# total = kinetic + internal + surface; surface: the potential"
        << " energy of a pair-force surface tension (0 for the others)" << nl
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
    const scalar ke = cloud.kineticEnergy();
    const scalar ie = cloud.internalEnergy();
    const vector mom = cloud.momentum();

    energyFile_()
        << runTime_.value() << tab << ke << tab << ie << tab << ke + ie + surfaceEnergy
        << tab << surfaceEnergy << endl;
    conservationFile_()
        << runTime_.value() << tab << cloud.totalMass() << tab
        << mom.x() << tab << mom.y() << tab << mom.z() << tab
        << cloud.size() << endl;
}
