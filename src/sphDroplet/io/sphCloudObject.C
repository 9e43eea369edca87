#include "sphCloudObject.H"

namespace Foam
{
    defineTypeNameAndDebug(sphCloudObject, 0);
}


bool Foam::sphCloudObject::gather() const
{
    if (gatheredStep_ != system_.stepIndex())
    {
        gathered_ = decomposition_.gather(system_.cloud(), system_.pressure());
        gatheredStep_ = system_.stepIndex();
    }
    return Pstream::master();
}


const Foam::sphParticles& Foam::sphCloudObject::cloud() const
{
    return gathered_;
}


Foam::tmp<Foam::scalarField> Foam::sphCloudObject::pressure() const
{
    return tmp<scalarField>(new scalarField(gathered_.p));
}


const Foam::clusterAnalysis& Foam::sphCloudObject::clusters() const
{
    const sphParticles& cloud = this->cloud();
    if
    (
        !clusters_
     || clusterStep_ != system_.stepIndex()
     || clusterSize_ != cloud.size()
    )
    {
        clusters_.reset
        (
            new clusterAnalysis
            (
                cloud.x,
                cloud.U,
                cloud.mass,
                cloud.dropId,
                drops_.names().size(),
                system_.kernel().rSupport(),
                drops_.dx()
            )
        );
        clusterStep_ = system_.stepIndex();
        clusterSize_ = cloud.size();
    }
    return *clusters_;
}
