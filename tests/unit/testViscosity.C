// Laminar viscosity in its two pair forms: the dissipation of linear
// velocity fields against 2 mu e:e, conservation
#include "sphSystem.H"
#include "testHelpers.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

const boundBox bigBox(vector::uniform(-1), vector::uniform(1));

// Tait liquid at rest density (no pressure force), no artificial viscosity
std::string viscousText(const std::string& model, const scalar mu)
{
    return
        "kernel cubicBSpline; hByDx 1.3; densityTreatment continuity;"
        " densityReinitialisation { model none; interval 0; }"
        " XSPH { epsilon 0; } internalEnergy true;"
        " equationOfState { model Tait; rho0 1000; c0 20; gamma 7; }"
        " viscosity { model " + model + "; mu " + std::to_string(mu) + "; }";
}

// Heating rate rho de/dt of the centre particle of a lattice cube moving
// with u = G x: the dissipation per volume of the pair form
scalar centreDissipation(const std::string& model, const tensor& G)
{
    const label n = 13;
    const scalar dx = 1e-6, rho0 = 1000, mu = 1e-3;
    sphParticles cloud(sphParticles::cube(n, dx, rho0));
    const vector centre(vector::uniform(0.5*(n - 1)*dx));
    label iCentre = -1;
    forAll(cloud.x, i)
    {
        cloud.U[i] = G & (cloud.x[i] - centre);
        if (mag(cloud.x[i] - centre) < 1e-3*dx)
        {
            iCentre = cloud.origId[i];
        }
    }
    sphSystem sph
    (
        sphTest::dictFromString(viscousText(model, mu)),
        std::move(cloud),
        dx,
        bigBox
    );
    sph.start();
    const sphParticles& c = sph.cloud();
    const label i = sphTest::byOrigId(c, iCentre);
    if (i < 0)
    {
        ADD_FAILURE() << "no centre particle";
        return 0;
    }
    // The interior of a linear field has no net viscous force
    EXPECT_LT(mag(c.dUdt[i]), 1e-9*mu*mag(G)/(rho0*dx)) << model;
    return rho0*c.dedt[i];
}

} // End anonymous namespace


TEST(viscosity, dissipationOfLinearFlowsAgainstTwoMuEE)
{
    const scalar mu = 1e-3, s = 1e4;

    // Simple shear u = (s y, 0, 0): 2 mu e:e = mu |grad u|^2 = mu s^2
    const tensor shear(0, s, 0, 0, 0, 0, 0, 0, 0);
    // Irrotational strain u = s (x, -y/2, -z/2), the flow of a capillary
    // mode: 2 mu e:e = 3 mu s^2, and mu |grad u|^2 = 1.5 mu s^2
    const tensor strain(s, 0, 0, 0, -0.5*s, 0, 0, 0, -0.5*s);
    const scalar twoMuEEshear = mu*sqr(s);
    const scalar twoMuEEstrain = 3*mu*sqr(s);

    // Morris, a Laplacian, dissipates mu |grad u|^2: all of 2 mu e:e in
    // the shear, half of it in the irrotational strain
    EXPECT_NEAR
    (
        centreDissipation("morris", shear), twoMuEEshear, 0.02*twoMuEEshear
    );
    EXPECT_NEAR
    (
        centreDissipation("morris", strain),
        0.5*twoMuEEstrain,
        0.02*twoMuEEstrain
    );

    // monaghanCleary dissipates 2 mu e:e in both. On the cubic lattice its
    // fourth moments are cubic, not isotropic: the coefficient is c_s for
    // a shear along the lattice axes and c_s + c_a for a strain along them
    // (measured 0.894 and 1.122); over the orientations of the flow it
    // averages to c_s + (2/5) c_a
    const scalar cShear =
        centreDissipation("monaghanCleary", shear)/twoMuEEshear;
    const scalar cStrain =
        centreDissipation("monaghanCleary", strain)/twoMuEEstrain;
    EXPECT_NEAR(cShear + 0.4*(cStrain - cShear), 1, 0.02)
        << "shear " << cShear << ", strain " << cStrain;
}


TEST(viscosity, monaghanClearyConservesMomentumAngularMomentumAndEnergy)
{
    sphParticles cloud(sphTest::randomCloud(1500, 15e-6, 5));
    sphSystem sph
    (
        sphTest::dictFromString(viscousText("monaghanCleary", 1e-3)),
        std::move(cloud),
        1e-6,
        bigBox
    );
    sph.start();
    const sphParticles& c = sph.cloud();

    const sphTest::rateSums r(sphTest::sumRates(c));
    EXPECT_GT(r.forceScale, 0);
    EXPECT_LT(mag(r.force), 1e-12*r.forceScale);
    // Pair forces along the line of centres: no torque
    EXPECT_LT(mag(r.torque), 1e-12*r.torqueScale);
    EXPECT_LT(mag(r.kineticPower + r.internalPower), 1e-10*r.powerScale);
}
