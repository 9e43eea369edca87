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


TEST(particleShifting, aGivenColourGradientIsUsedAsItsOwn)
{
    // The colour gradient handed in (the surface force's cache) gives the
    // shift of the shifting's own colour pass, bit for bit, fields included
    const scalar dx = 1e-6;
    sphParticles cloud(sphParticles::cube(9, dx, 1000));
    cloud.x[40].x() += 0.2*dx;
    forAll(cloud.U, i)
    {
        cloud.U[i] = vector(1e3*cloud.x[i].y(), 0, 0);
    }
    autoPtr<sphKernel> kernel
    (
        sphKernel::New(sphTest::dictFromString("kernel cubicBSpline; hByDx 1.3;"), dx)
    );
    cellLinkedList neighbours(kernel->rSupport());
    labelList newToOld;
    neighbours.build(cloud.x, newToOld);
    cloud.reorder(newToOld);
    const particleShifting shifting
    (
        sphTest::dictFromString("particleShifting { coefficient 0.05; }")
    );
    const vectorField gradC
    (
        sphTools::colourGradient
        (
            cloud.x, scalarField(cloud.mass/cloud.rho), neighbours, *kernel
        )
    );

    sphParticles own(cloud), given(cloud);
    shifting.shift(own, neighbours, *kernel);
    shifting.shift(given, neighbours, *kernel, &gradC);
    EXPECT_GT(max(mag(own.x - cloud.x)), 1e-4*dx);
    forAll(own.x, i)
    {
        EXPECT_EQ(given.x[i], own.x[i]);
        EXPECT_EQ(given.U[i], own.U[i]);
        EXPECT_EQ(given.rho[i], own.rho[i]);
    }
    EXPECT_EQ(shifting.nLoops(true), 1);
    EXPECT_EQ(shifting.nLoops(false), 2);
}


TEST(particleShifting, withLaggedCsfNormalsTheShiftTakesTheCsfColourCache)
{
    // At rest and for a step too short to drift, the cache of the last
    // evaluation is the colour gradient of the present positions: the
    // shift is that of its own colour pass (laggedNormals false) to
    // rounding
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
    // Neither the shift nor csf ran a colour pass of its own: the rate
    // loop and the field correction, against those and two colour passes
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
