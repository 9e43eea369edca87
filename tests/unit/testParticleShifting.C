// Particle shifting: a displaced particle moves back towards the regular
// arrangement; none at the free surface; bad input
#include "sphSystem.H"
#include "particleShifting.H"
#include "sphOperators.H"
#include "testHelpers.H"
#include <gtest/gtest.h>
#include <utility>

using namespace Foam;

namespace
{

const boundBox bigBox(vector::uniform(-1), vector::uniform(1));

std::string shiftingText(const std::string& shifting)
{
    // At rest density, at rest: no force, so a step moves by the shift only
    return
        "kernel cubicBSpline; hByDx 1.3; densityTreatment continuity;"
        " densityReinitialisation { model none; interval 0; }"
        " XSPH { epsilon 0; } internalEnergy true;"
        " equationOfState { model Tait; rho0 1000; c0 20; gamma 7; }"
        + shifting;
}

// Position and velocity of the particle of original index id after a step
// (and the pairs that step visited)
std::pair<vector, vector> stateAfterStep
(
    sphParticles cloud,
    const label id,
    const std::string& text,
    const scalar dt = 1e-9,
    label* nPairs = nullptr
)
{
    sphSystem sph
    (
        sphTest::dictFromString(text), std::move(cloud), 1e-6, bigBox
    );
    sph.start();
    sph.evolve(dt);
    if (nPairs)
    {
        *nPairs = sph.nPairs();
    }
    const label i = sphTest::byOrigId(sph.cloud(), id);
    if (i < 0)
    {
        ADD_FAILURE() << "particle " << id << " lost";
        return {Zero, Zero};
    }
    return {sph.cloud().x[i], sph.cloud().U[i]};
}

vector afterStep(const sphParticles& cloud, const label id, const std::string& text)
{
    return stateAfterStep(cloud, id, text).first;
}

// Index of the particle at p
label particleAt(const sphParticles& cloud, const vector& p, const scalar dx)
{
    forAll(cloud.x, i)
    {
        if (mag(cloud.x[i] - p) < 1e-3*dx) return i;
    }
    return -1;
}

} // End anonymous namespace


TEST(particleShifting, displacedParticleMovesBackInTheBulkNotAtTheSurface)
{
    const label n = 9;
    const scalar dx = 1e-6;
    const std::string on(" particleShifting { coefficient 0.05; }");
    sphParticles cloud(sphParticles::cube(n, dx, 1000));

    // The centre particle and the centre of the top face, moved along x
    const label centre = particleAt(cloud, vector(4*dx, 4*dx, 4*dx), dx);
    const label top = particleAt(cloud, vector(4*dx, 4*dx, 8*dx), dx);
    ASSERT_GE(centre, 0);
    ASSERT_GE(top, 0);
    const vector siteC(cloud.x[centre]), siteT(cloud.x[top]);
    cloud.x[centre].x() += 0.2*dx;
    cloud.x[top].x() += 0.2*dx;

    const vector xC(afterStep(cloud, centre, shiftingText(on)));
    const vector xT(afterStep(cloud, top, shiftingText(on)));
    EXPECT_LT(xC.x(), siteC.x() + 0.2*dx - 1e-3*dx);     // back towards the site
    EXPECT_GT(xC.x(), siteC.x());                       // not past it
    // No shift at the free surface (its grad C is the normal)
    EXPECT_EQ(xT, siteT + vector(0.2*dx, 0, 0));

    // Without the sub-dictionary nothing moves
    const vector xOff(afterStep(cloud, centre, shiftingText("")));
    EXPECT_EQ(xOff, siteC + vector(0.2*dx, 0, 0));
}


TEST(particleShifting, fieldCorrectionCarriesALinearVelocityField)
{
    // A shear U_x = s y; the centre particle displaced along y shifts back
    // by dy and, corrected, takes the velocity s y of its new position
    const label n = 9;
    const scalar dx = 1e-6, s = 1e3;
    sphParticles cloud(sphParticles::cube(n, dx, 1000));
    const label centre = particleAt(cloud, vector(4*dx, 4*dx, 4*dx), dx);
    ASSERT_GE(centre, 0);
    cloud.x[centre].y() += 0.2*dx;
    forAll(cloud.U, i)
    {
        cloud.U[i] = vector(s*cloud.x[i].y(), 0, 0);
    }
    const vector U0(cloud.U[centre]);

    // A step short enough for the drift to be negligible beside the shift
    const std::string base(" viscosity { model none; }");
    const auto on = stateAfterStep
    (
        cloud, centre,
        shiftingText(base + " particleShifting { coefficient 0.05; }"), 1e-15
    );
    const auto off = stateAfterStep
    (
        cloud, centre,
        shiftingText
        (
            base + " particleShifting { coefficient 0.05; fieldCorrection false; }"
        ),
        1e-15
    );
    const scalar dy = on.first.y() - (4 + 0.2)*dx;
    ASSERT_LT(dy, -1e-3*dx);
    EXPECT_EQ(on.first, off.first);                     // the same shift
    EXPECT_NEAR(off.second.x(), U0.x(), 1e-9*mag(s*dy)); // carried unchanged
    // Corrected by s dy to the lattice's gradient accuracy (1%)
    EXPECT_NEAR(on.second.x() - U0.x(), s*dy, 0.02*mag(s*dy));
    EXPECT_NEAR(on.second.y(), 0, 1e-9*mag(s*dy));
}


TEST(particleShifting, theShiftOfTheRateLoopIsThatOfItsOwnPairSums)
{
    // The shift and field correction summed in the rate loop against the
    // same sums pair by pair: dx = -A h^2 grad C of the last evaluation,
    // dU_i = sum_j V_j (U_j - U_i) F_ij dx_i . x_ij
    const scalar dx = 1e-6, A = 0.05;
    sphParticles cloud(sphParticles::cube(9, dx, 1000));
    cloud.x[40].x() += 0.2*dx;
    cloud.x[41].y() -= 0.1*dx;
    forAll(cloud.U, i)
    {
        cloud.U[i] = vector(1e3*cloud.x[i].y(), 0, 2e2*cloud.x[i].x());
    }
    sphSystem sph
    (
        sphTest::dictFromString
        (
            shiftingText
            (
                " viscosity { model none; } particleShifting { coefficient 0.05; }"
            )
        ),
        std::move(cloud), dx, bigBox
    );
    sph.start();
    const sphParticles before(sph.cloud());
    const sphKernel& kernel = sph.kernel();
    const scalar h = kernel.h();
    const scalarField V(before.mass/before.rho);
    const vectorField gradC
    (
        sphTools::colourGradient(before.x, V, sph.neighbours(), kernel)
    );
    vectorField shift(gradC.size(), Zero), dU(gradC.size(), Zero);
    forAll(shift, i)
    {
        if (mag(gradC[i])*h <= 0.1)
        {
            shift[i] = -A*sqr(h)*gradC[i];
        }
    }
    sph.neighbours().forEachNeighbourSerial
    (
        before.x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector& xij, const scalar r2)
        {
            scalar W, F;
            kernel.WF(r2, W, F);
            dU[i] += V[j]*F*(shift[i] & xij)*(before.U[j] - before.U[i]);
        }
    );

    // A step too short to drift (U dt below 1e-17 m): what moves is the
    // shift
    sph.evolve(1e-15);
    const sphParticles& after = sph.cloud();
    EXPECT_GT(max(mag(shift)), 1e-4*dx);
    EXPECT_GT(max(mag(dU)), 1e-6);
    forAll(before.x, k)
    {
        const label i = sphTest::byOrigId(after, before.origId[k]);
        ASSERT_GE(i, 0);
        EXPECT_LT(mag(after.x[i] - before.x[k] - shift[k]), 1e-6*max(mag(shift)));
        EXPECT_LT(mag(after.U[i] - before.U[k] - dU[k]), 1e-9*max(mag(dU)));
    }
}


TEST(particleShifting, withLaggedCsfNormalsTheShiftTakesTheCsfColourCache)
{
    // At rest and for a step too short to drift, the cache of the last
    // evaluation is the colour gradient of the present positions: the
    // shift is that of csf's colour of the present positions
    // (laggedNormals false) to rounding
    const label n = 9;
    const scalar dx = 1e-6;
    sphParticles cloud(sphParticles::cube(n, dx, 1000));
    const label centre = particleAt(cloud, vector(4*dx, 4*dx, 4*dx), dx);
    ASSERT_GE(centre, 0);
    cloud.x[centre].x() += 0.2*dx;
    const std::string csf
    (
        " viscosity { model none; } particleShifting { coefficient 0.05; }"
        " surfaceTension { model csf; sigma 0.0728; laggedNormals "
    );
    label pairsLagged = 0, pairsPresent = 0;
    const vector lagged
    (
        stateAfterStep
        (
            cloud, centre, shiftingText(csf + "true; }"), 1e-15, &pairsLagged
        ).first
    );
    const vector present
    (
        stateAfterStep
        (
            cloud, centre, shiftingText(csf + "false; }"), 1e-15, &pairsPresent
        ).first
    );
    ASSERT_LT(lagged.x(), (4 + 0.2)*dx - 1e-3*dx);      // it shifted
    EXPECT_LT(mag(lagged - present), 1e-9*dx);
    // Neither the shift nor csf ran a pass of its own: the rate loop
    // alone, against it and csf's colour pass
    EXPECT_EQ(pairsPresent, 2*pairsLagged);
}


TEST(particleShifting, badInputIsRejected)
{
    // Missing, negative and unknown entries, each named
    const std::pair<const char*, std::vector<std::string>> bad[] =
    {
        {" particleShifting { }", {"'coefficient'", "not found"}},
        {
            " particleShifting { coefficient -1; }",
            {"'coefficient'", "positive"}
        },
        {
            " particleShifting { coefficient 0.05; threshold 0.1; }",
            {"Unknown entry 'threshold'", "freeSurfaceThreshold"}
        }
    };
    for (const auto& b : bad)
    {
        sphTest::expectIOError
        (
            [&]
            {
                sphParticles cloud(sphParticles::cube(3, 1e-6, 1000));
                sphSystem
                (
                    sphTest::dictFromString(shiftingText(b.first)),
                    std::move(cloud),
                    1e-6,
                    bigBox
                );
            },
            b.second
        );
    }
}
