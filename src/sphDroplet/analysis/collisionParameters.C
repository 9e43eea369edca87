#include "collisionParameters.H"
#include "mathematicalConstants.H"

Foam::collisionParameters::collisionParameters
(
    const dropletSet& drops,
    const scalar rho0
)
{
    const label nDrops = drops.names().size();
    dropMass.setSize(nDrops);
    scalarField d(nDrops);
    forAll(d, k)
    {
        const scalar V =
            4.0/3.0*constant::mathematical::pi*cmptProduct(drops.semiAxes()[k]);
        dropMass[k] = rho0*V;
        d[k] = 2*cbrt(cmptProduct(drops.semiAxes()[k]));
    }

    if (nDrops < 2)
    {
        dSmall = dLarge = d[0];
        return;
    }

    dSmall = min(d[0], d[1]);
    dLarge = max(d[0], d[1]);
    sizeRatio = dSmall/dLarge;

    const vector& c0 = drops.centres()[0];
    const vector& c1 = drops.centres()[1];
    const vector Ur(drops.velocities()[0] - drops.velocities()[1]);
    relativeVelocity = mag(Ur);

    const vector dc(c1 - c0);
    if (relativeVelocity > VSMALL)
    {
        const vector e(Ur/relativeVelocity);
        const vector perp(dc - (dc & e)*e);
        impactParameter = 2*mag(perp)/(dSmall + dLarge);
    }

    planeNormal = dc/max(mag(dc), VSMALL);
    planePoint = c0 + dc*(0.5*d[0]/(0.5*d[0] + 0.5*d[1]));
    planeVelocity =
        (dropMass[0]*drops.velocities()[0] + dropMass[1]*drops.velocities()[1])
       /(dropMass[0] + dropMass[1]);
}
