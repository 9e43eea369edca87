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
        axis = e;
        const vector perp(dc - (dc & e)*e);
        impactParameter = 2*mag(perp)/(dSmall + dLarge);
    }

    planeNormal = dc/max(mag(dc), VSMALL);
    planePoint = c0 + dc*(0.5*d[0]/(0.5*d[0] + 0.5*d[1]));
    planeVelocity =
        (dropMass[0]*drops.velocities()[0] + dropMass[1]*drops.velocities()[1])
       /(dropMass[0] + dropMass[1]);
}


Foam::collisionParameters::collisionParameters
(
    const scalar dLarge,
    const scalar sizeRatio,
    const scalar relativeVelocity,
    const scalar impactParameter,
    const scalar gap,
    const scalar rho0
)
:
    dSmall(sizeRatio*dLarge),
    dLarge(dLarge),
    sizeRatio(sizeRatio),
    relativeVelocity(relativeVelocity),
    impactParameter(impactParameter),
    gap(gap),
    planeVelocity(Zero),
    dropMass(2)
{
    dropMass[0] = rho0*constant::mathematical::pi/6*pow3(dLarge);
    dropMass[1] = rho0*constant::mathematical::pi/6*pow3(dSmall);

    FixedList<point, 2> c;
    FixedList<vector, 2> U;
    layout(c, U);
    const vector dc(c[1] - c[0]);
    planeNormal = dc/max(mag(dc), VSMALL);
    planePoint = c[0] + dc*(dLarge/(dLarge + dSmall));
}


Foam::scalar Foam::collisionParameters::weberVelocity
(
    const scalar We,
    const scalar rho,
    const scalar sigma,
    const scalar dSmall
)
{
    return Foam::sqrt(We*sigma/(rho*dSmall));
}


void Foam::collisionParameters::layout
(
    FixedList<point, 2>& centres,
    FixedList<vector, 2>& velocities
) const
{
    // Masses in proportion to the cubes of the radii
    const scalar Rl = 0.5*dLarge, Rs = 0.5*dSmall;
    const scalar ml = pow3(Rl), ms = pow3(Rs), M = ml + ms;
    const scalar L = Rl + Rs + gap*dSmall;
    const scalar X = impactParameter*(Rl + Rs);

    // + 0.0 turns a -0 into 0, which a case file should not show
    centres[0] = point(-L*ms/M + 0.0, X*ms/M + 0.0, 0);
    centres[1] = point(L*ml/M + 0.0, -X*ml/M + 0.0, 0);
    velocities[0] = vector(relativeVelocity*ms/M + 0.0, 0, 0);
    velocities[1] = vector(-relativeVelocity*ml/M + 0.0, 0, 0);
}
