#include "sphCloudObject.H"

namespace Foam
{
    defineTypeNameAndDebug(sphCloudObject, 0);
}


const Foam::clusterAnalysis& Foam::sphCloudObject::clusters() const
{
    const sphParticles& cloud = system_.cloud();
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
