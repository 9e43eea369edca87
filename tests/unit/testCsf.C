// csf: the curvature term summed in the rate loop (csfTerm) gives the force
// of the curvature that csf::curvature reports (and sphModelFields writes)
#include "csf.H"
#include "sphSystem.H"
#include "sphOperators.H"
#include "testHelpers.H"
#include "testRateLoop.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

const boundBox bigBox(vector::uniform(-1), vector::uniform(1));
const scalar dx = 1e-6;

//- A drop of radius 5 dx cut from the lattice, its density varied
sphParticles drop()
{
    DynamicList<vector> pts;
    for (label i = -6; i <= 6; ++i)
    for (label j = -6; j <= 6; ++j)
    for (label k = -6; k <= 6; ++k)
    {
        const vector p(dx*vector(i, j, k));
        if (mag(p) < 5*dx) pts.append(p);
    }
    sphParticles cloud(sphTest::cloudAt(pts, dx));
    forAll(cloud.rho, i)
    {
        cloud.rho[i] *= 1 + 0.01*std::sin(1e6*cloud.x[i].x() + 3*i);
    }
    return cloud;
}

std::string text(const std::string& surfaceTension)
{
    return sphTest::sphPropertiesText("continuity")
      + " surfaceTension { " + surfaceTension + " }";
}

const std::string csfEntries =
    "model csf; sigma 0.0728; depthCorrection true; laggedNormals false;";

} // End anonymous namespace


TEST(csf, accelerationIsThatOfItsCurvature)
{
    sphSystem sph
    (
        sphTest::dictFromString(text(csfEntries)), drop(), dx, bigBox
    );
    sph.start();
    const sphParticles& cloud = sph.cloud();
    const auto& model =
        dynamic_cast<const surfaceTensions::csf&>(sph.surfaceTensionModel());

    vectorField a(cloud.size(), Zero);
    model.addAcceleration
    (
        cloud, cloud.rho, sph.neighbours(), sph.kernel(), a
    );

    scalarField c, kappa;
    vectorField n;
    model.curvature
    (
        cloud, cloud.rho, sph.neighbours(), sph.kernel(), c, n, kappa
    );
    label nSurface = 0;
    scalar aMax = 0;
    forAll(a, i)
    {
        vector ref(Zero);
        if (model.validNormal(n[i], sph.kernel()))
        {
            ++nSurface;
            const scalar k = surfaceTensions::csf::surfaceCurvature
            (
                kappa[i], c[i], sph.kernel()
            );
            ref = -2*0.0728*k/cloud.rho[i]*n[i];
        }
        aMax = max(aMax, mag(ref));
        EXPECT_LE(mag(a[i] - ref), 1e-12*mag(ref)) << i;
    }
    EXPECT_GT(nSurface, 100);
    EXPECT_GT(aMax, 0);
}


TEST(csf, rateLoopAddsTheTerm)
{
    // The rates with csf less those without it are csf's acceleration
    sphSystem withCsf
    (
        sphTest::dictFromString(text(csfEntries)), drop(), dx, bigBox
    );
    sphSystem without
    (
        sphTest::dictFromString(text("model none;")), drop(), dx, bigBox
    );
    sphTest::expectRateLoopAddsSurfaceForce(withCsf, without);
}


TEST(csf, laggedNormalsAreTheLastEvaluationsColour)
{
    const std::string lagged =
        "model csf; sigma 0.0728; depthCorrection true;";
    sphSystem sph(sphTest::dictFromString(text(lagged)), drop(), dx, bigBox);
    sphSystem ref(sphTest::dictFromString(text(csfEntries)), drop(), dx, bigBox);

    // The first evaluation has no cache: it runs the colour pass, as
    // current normals do, and the loop leaves the same colour in the cache
    sph.start();
    ref.start();
    const sphParticles& cloud = sph.cloud();
    scalarField c;
    vectorField g;
    sphTools::colourAndGradient
    (
        cloud.x, cloud.mass/cloud.rho, sph.neighbours(), sph.kernel(), c, g
    );
    EXPECT_GT(min(c), 0);
    forAll(c, i)
    {
        EXPECT_EQ(cloud.colour[i], c[i]) << i;
        EXPECT_EQ(cloud.gradColour[i], g[i]) << i;
        EXPECT_EQ(cloud.dUdt[i], ref.cloud().dUdt[i]) << i;
    }

    // At the same positions the cached normals are the present ones: a
    // second evaluation from the cache gives the same rates bit for bit
    sph.start();
    forAll(c, i)
    {
        EXPECT_EQ(cloud.dUdt[i], ref.cloud().dUdt[i]) << i;
    }

    // After a step the force is that of the normals one step back: close
    // to the present normals' but not the same
    const scalar dt = 0.2*sph.stableDeltaT(0.2);
    sph.evolve(dt);
    ref.evolve(dt);
    scalar dMax = 0, aMax = 0;
    forAll(c, i)
    {
        ASSERT_EQ(cloud.origId[i], ref.cloud().origId[i]);
        dMax = max(dMax, mag(cloud.dUdt[i] - ref.cloud().dUdt[i]));
        aMax = max(aMax, mag(ref.cloud().dUdt[i]));
    }
    EXPECT_GT(dMax, 0);
    EXPECT_LT(dMax, 1e-2*aMax);
}
