// Area surface energy: kinetic + internal + surface energy is conserved by
// the rates, momentum and angular momentum are conserved, the calibration
// gives sigma per unit area of a lattice face, and the area follows a dilation
#include "areaEnergy.H"
#include "surfaceEnergyCases.H"
#include "mathematicalConstants.H"
#include <gtest/gtest.h>

using namespace Foam;
using surfaceTensions::areaEnergy;

namespace
{

using namespace sphTest;

const scalar dx = energyDx;

autoPtr<sphKernel> makeKernel()
{
    return makeEnergyKernel();
}

autoPtr<surfaceTension> makeModel(const scalar sigma)
{
    return makeEnergyModel(modelText("areaEnergy", sigma));
}

autoPtr<surfaceTension> makeModelFrom(const std::string& text)
{
    return makeEnergyModel(text);
}

struct areaBall : ballCase
{
    areaBall(const scalar RbyDx, const scalar jitter)
    :
        ballCase("areaEnergy", RbyDx, jitter)
    {}
};

} // End anonymous namespace


class areaEnergyJitter : public ::testing::TestWithParam<scalar> {};

TEST_P(areaEnergyJitter, kineticPlusInternalPlusSurfaceEnergyIsConserved)
{
    // The rates of a jittered, moving ball: the powers of the forces into
    // kinetic and internal energy against the rate of change of E along
    // the motion (positions by U, volumes by the continuity equation);
    // the larger jitter brings pairs inside the repulsive core
    autoPtr<sphSystem> sph
    (
        startedInviscid
        (
            "areaEnergy", jitteredBall(4.5, GetParam()), 5, true,
            "continuity", ""
        )
    );
    EXPECT_LT(surfacePowerImbalance(sph()), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(areaEnergy, areaEnergyJitter, ::testing::Values(0.3, 0.7));

TEST(areaEnergy, conservesLinearAndAngularMomentum)
{
    areaBall b(5, 0.4);
    const std::pair<scalar, scalar> res(b.momentumResiduals());
    EXPECT_LT(res.first, 1e-12);
    EXPECT_LT(res.second, 1e-12);
}


namespace
{

//- The coefficient a of E(n) = a n^2 + b n + c for lattice cubes of n^3
//  particles (exact for n beyond the support): the faces' energy over
//  their area, 6 sigma dx^2; with summation, the volumes 1/n of the
//  summation density (numberDensity)
scalar faceEnergyCoefficient(const scalar sigma, const bool summation)
{
    scalarList E(3);
    const labelList sides({12, 16, 20});
    forAll(sides, k)
    {
        autoPtr<sphKernel> kernel(makeKernel());
        cellLinkedList neighbours(kernel->rSupport());
        sphParticles cloud(sphParticles::cube(sides[k], dx, 1000));
        labelList newToOld;
        neighbours.build(cloud.x, newToOld);
        cloud.reorder(newToOld);
        autoPtr<surfaceTension> model(makeModel(sigma));
        if (summation)
        {
            scalarField n(cloud.size(), kernel->Wtab(0));
            neighbours.forEachNeighbour
            (
                cloud.x, kernel->rSupport2(),
                [&](const label i, const label, const vector&, const scalar r2)
                {
                    n[i] += kernel->Wtab(r2);
                }
            );
            cloud.rho = cloud.mass*n;
            model->setNumberDensity(true);
        }
        model->prepare(cloud, cloud.rho, kernel());
        E[k] = model->surfaceEnergy(cloud, neighbours, kernel());
    }
    const scalar n0 = 12, n1 = 16, n2 = 20;
    return ((E[2] - E[1])/(n2 - n1) - (E[1] - E[0])/(n1 - n0))/(n2 - n0);
}

} // End anonymous namespace


TEST(areaEnergy, noForceOrEnergyInsideALattice)
{
    // The interior of a cube: gradients vanish there, so the energy is that
    // of its faces, edges and corners; a quadratic fit over the side gives
    // the face energy, 6 sigma L^2
    const scalar sigma = 0.0728;
    EXPECT_NEAR
    (
        faceEnergyCoefficient(sigma, false), 6*sigma*sqr(dx),
        1e-9*sigma*sqr(dx)
    );
}


TEST(areaEnergy, summationCalibrationGivesSigmaPerFaceArea)
{
    // As above with the summation density's volumes 1/n: the calibration
    // on them gives the faces sigma per unit area
    const scalar sigma = 0.0728;
    EXPECT_NEAR
    (
        faceEnergyCoefficient(sigma, true), 6*sigma*sqr(dx),
        1e-5*sigma*sqr(dx)
    );
}


TEST(areaEnergy, energyIsUnchangedByADilation)
{
    // A ball of the lattice and the same ball spread by 2%: the area
    // measure follows the shape, not the particles' spacing, so E changes
    // as the area, by 4%
    areaBall b(6, 0);
    b.model->prepare(b.cloud, b.cloud.rho, b.kernel());
    const scalar E0 = b.energy();
    b.cloud.x *= 1.02;
    b.cloud.rho /= pow3(1.02);
    b.rebin();
    EXPECT_NEAR(b.energy()/E0, sqr(1.02), 0.01);
}


TEST(areaEnergy, unknownEntryIsRefusedWithItsName)
{
    std::string msg;
    try
    {
        makeModelFrom("surfaceTension { model areaEnergy; sigmaa 1; }");
    }
    catch (const IOerror& err)
    {
        msg = err.message();
    }
    EXPECT_NE(msg.find("sigmaa"), std::string::npos) << msg;
    EXPECT_NE(msg.find("sigma"), std::string::npos) << msg;
}


TEST(areaEnergy, latticeBallEnergyIsSigmaTimesItsArea)
{
    areaBall b(10, 0);
    b.model->prepare(b.cloud, b.cloud.rho, b.kernel());
    const scalar R = std::cbrt(3*b.cloud.size()/(4*constant::mathematical::pi))*dx;
    const scalar ratio = b.energy()/(0.0728*4*constant::mathematical::pi*sqr(R));
    EXPECT_NEAR(ratio, 1, 0.1);
}


TEST(areaEnergy, summationDensityWithClippedTaitIsThePotentialsGradient)
{
    // Summation density (rho_i = m_i n_i(x), V_i = 1/n_i) and Tait without
    // tension (pMin 0): the rates derive from the potential
    // U(x) = sum_i m_i e(rho_i(x)) + E(x). Along the motion of a jittered
    // ball, the internal power is dU_int/dt and the kinetic power -dU/dt
    autoPtr<sphSystem> tSph
    (
        startedInviscid
        (
            "areaEnergy", jitteredBall(4.5, 0.3), 7, false, "numberDensity",
            " pMin 0;"
        )
    );
    const sphSystem& sph = tSph();
    const sphParticles& c = sph.cloud();
    const sphTest::rateSums r(sphTest::sumRates(c));
    label nTension = 0, nCompressed = 0;
    forAll(c.rho, i)
    {
        (c.rho[i] < 1000 ? nTension : nCompressed) += 1;
    }
    ASSERT_GT(nTension, 0);
    ASSERT_GT(nCompressed, 0);

    // Tait's e(rho) clipped at p = 0: constant below rho0
    const scalar B = 1000*sqr(20.0)/7;
    auto eClipped = [&](const scalar rho)
    {
        return
            rho < 1000 ? 0
          : B/1000*((std::pow(rho/1000, 6) - 1)/6 + 1000/rho - 1);
    };
    const scalar eps = 1e-7*dx;
    scalar Uint[2], E[2];
    for (const label side : {0, 1})
    {
        sphParticles moved(c);
        moved.x += (side ? eps : -eps)*c.U;
        // (the analytic kernel: the table's W is not differentiable)
        scalarField n(moved.size(), sph.kernel().W(0));
        sph.neighbours().forEachNeighbour
        (
            moved.x, sph.kernel().rSupport2(),
            [&](const label i, const label, const vector&, const scalar r2)
            {
                n[i] += sph.kernel().W(std::sqrt(r2));
            }
        );
        moved.rho = moved.mass*n;
        Uint[side] = 0;
        forAll(moved.rho, i)
        {
            Uint[side] += moved.mass[i]*eClipped(moved.rho[i]);
        }
        E[side] = sph.surfaceTensionModel().surfaceEnergy
        (
            moved, sph.neighbours(), sph.kernel()
        );
    }
    const scalar dUintdt = (Uint[1] - Uint[0])/(2*eps);
    const scalar dEdt = (E[1] - E[0])/(2*eps);
    ASSERT_GT(mag(dEdt), 0);
    ASSERT_GT(mag(dUintdt), 0);
    EXPECT_LT(mag(r.internalPower - dUintdt), 1e-6*mag(dUintdt));
    EXPECT_LT
    (
        mag(r.kineticPower + dUintdt + dEdt),
        1e-6*(r.powerScale + mag(dEdt))
    );
}
