// Ashgriz & Poo's regime boundaries and the collision layout
#include "ashgrizPoo.H"
#include "collisionParameters.H"
#include "testHelpers.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

// The boundaries for equal drops, evaluated from the paper's formulas and
// rounded as in its regime map: B, We_R, We_S and the tolerance of each
// (half of the last digit given); 0 marks a boundary that does not exist
struct boundary { scalar B, weR, tolR, weS, tolS; };

const boundary equalDrops[] =
{
    {0.0, 18.67, 0.005, 0, 0},
    {0.05, 23.3, 0.05, 2765, 0.5},
    {0.1, 30.5, 0.05, 687, 0.5},
    {0.2, 73.5, 0.05, 168, 0.5},
    {0.3, 0, 0, 71.6, 0.05},
    {0.4, 0, 0, 37.9, 0.05},
    {0.5, 0, 0, 22.2, 0.05},
    {0.6, 0, 0, 13.4, 0.05},
    {0.7, 0, 0, 7.9, 0.05},
    {0.8, 0, 0, 4.2, 0.05},
};

} // End anonymous namespace


TEST(AshgrizPoo, EqualDropBoundaries)
{
    for (const boundary& b : equalDrops)
    {
        const scalar weR = ashgrizPoo::reflexiveWeber(b.B);
        const scalar weS = ashgrizPoo::stretchingWeber(b.B);
        if (b.weR > 0)
        {
            EXPECT_NEAR(weR, b.weR, b.tolR) << "We_R at B = " << b.B;
        }
        else
        {
            EXPECT_EQ(weR, VGREAT) << "We_R at B = " << b.B;
        }
        if (b.weS > 0)
        {
            EXPECT_NEAR(weS, b.weS, b.tolS) << "We_S at B = " << b.B;
        }
        else
        {
            EXPECT_EQ(weS, VGREAT) << "We_S at B = " << b.B;
        }
    }
}


TEST(AshgrizPoo, UnequalDropsFollowTheTrends)
{
    // A smaller partner separates reflexively later (more surface energy
    // per kinetic energy), and stretching needs less We as B grows
    EXPECT_GT(ashgrizPoo::reflexiveWeber(0, 0.5), ashgrizPoo::reflexiveWeber(0));
    scalar last = VGREAT;
    for (const scalar B : {0.1, 0.3, 0.5, 0.7, 0.9})
    {
        const scalar weS = ashgrizPoo::stretchingWeber(B, 0.75);
        EXPECT_LT(weS, last) << "B = " << B;
        EXPECT_GT(weS, 0) << "B = " << B;
        last = weS;
    }
}


TEST(AshgrizPoo, CrossCheckMatrixRegimes)
{
    // The SPH-VOF cross-check matrix (tutorials/interFoam/crossCheckMatrix)
    const struct { scalar We, B; const char* regime; } matrix[] =
    {
        {4.5, 0, "coalescence"},
        {10, 0, "coalescence"},
        {30, 0, "reflexiveSeparation"},
        {60, 0, "reflexiveSeparation"},
        {10, 0.5, "coalescence"},
        {60, 0.5, "stretchingSeparation"},
    };
    for (const auto& m : matrix)
    {
        EXPECT_EQ(ashgrizPoo::expectedRegimeName(m.We, m.B), word(m.regime))
            << "We " << m.We << ", B " << m.B;
    }
    // Where both boundaries are exceeded, stretching is the one expected
    EXPECT_EQ
    (
        ashgrizPoo::expectedRegime(200, 0.2),
        collisionRegime::regime::stretchingSeparation
    );
}


TEST(CollisionParameters, LayoutReadsBackAsTheSameCollision)
{
    const scalar rho = 998, sigma = 0.0728, dLarge = 300e-6;
    for (const scalar B : {0.0, 0.5})
    for (const scalar ratio : {1.0, 0.8})
    {
        const scalar V =
            collisionParameters::weberVelocity(30, rho, sigma, ratio*dLarge);
        const collisionParameters set(dLarge, ratio, V, B, 0.1, rho);
        FixedList<point, 2> c;
        FixedList<vector, 2> U;
        set.layout(c, U);

        // The drops as constant/dropletProperties gives them to the solver
        OStringStream os;
        os.precision(17);
        os  << "spacing 2e-5; drops { large { centre " << c[0]
            << "; diameter " << dLarge << "; velocity " << U[0]
            << "; } small { centre " << c[1] << "; diameter "
            << ratio*dLarge << "; velocity " << U[1] << "; } }";
        const dropletSet drops(sphTest::dictFromString(os.str()));
        const collisionParameters read(drops, rho);

        const std::string where =
            "B " + std::to_string(B) + ", size ratio " + std::to_string(ratio);
        EXPECT_NEAR(read.weber(rho, sigma), 30, 1e-9) << where;
        EXPECT_NEAR(read.impactParameter, B, 1e-12) << where;
        EXPECT_NEAR(read.sizeRatio, ratio, 1e-12) << where;
        // Centre of mass at the origin and at rest
        const scalar m0 = pow3(dLarge), m1 = pow3(ratio*dLarge);
        EXPECT_LT(mag(m0*c[0] + m1*c[1])/(m0 + m1), 1e-12*dLarge) << where;
        EXPECT_LT(mag(m0*U[0] + m1*U[1])/(m0 + m1), 1e-12*V) << where;
        // The surfaces gap*d_small apart along the relative velocity
        EXPECT_NEAR
        (
            c[1].x() - c[0].x(), 0.5*dLarge*(1 + ratio) + 0.1*ratio*dLarge,
            1e-12*dLarge
        ) << where;
        // The contact plane of the description is the solver's
        EXPECT_LT(mag(read.planePoint - set.planePoint), 1e-12*dLarge) << where;
    }
}
