#include "dropPressure.H"
#include "mathematicalConstants.H"

Foam::scalar Foam::dropPressure::centrePressure
(
    const sphParticles& cloud,
    const scalarField& p,
    const sphKernel& kernel,
    const labelList& clusterOf,
    const label k,
    const point& c
)
{
    scalar sumPW = 0, sumW = 0;
    forAll(cloud.x, j)
    {
        if (clusterOf[j] != k) continue;
        const scalar r2 = magSqr(c - cloud.x[j]);
        if (r2 >= kernel.rSupport2()) continue;
        const scalar VW = cloud.mass[j]/cloud.rho[j]*kernel.Wtab(r2);
        sumPW += VW*p[j];
        sumW += VW;
    }
    return sumW > 0 ? sumPW/sumW : 0;
}


Foam::scalar Foam::dropPressure::clusterRadius
(
    const sphParticles& cloud,
    const labelList& clusterOf,
    const label k
)
{
    scalar V = 0;
    forAll(cloud.x, j)
    {
        if (clusterOf[j] == k)
        {
            V += cloud.mass[j]/cloud.rho[j];
        }
    }
    return cbrt(3*V/(4*constant::mathematical::pi));
}
