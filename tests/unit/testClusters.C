// Cluster analysis and regime classification on synthetic particle sets
#include "clusterAnalysis.H"
#include "collisionRegime.H"
#include "testHelpers.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace Foam;

namespace
{

const scalar dx = 1e-6;
const scalar link = 2.6e-6;     // the kernel support, 2 h with h = 1.3 dx

// Lattice ellipsoid of semi-axes a around c
void addEllipsoid
(
    sphParticles& cloud,
    const point& c,
    const vector& a,
    const label dropId,
    const vector& U = Zero
)
{
    const label nx = label(a.x()/dx) + 1;
    const label ny = label(a.y()/dx) + 1;
    const label nz = label(a.z()/dx) + 1;
    DynamicList<point> pts;
    for (label i = -nx; i <= nx; ++i)
    for (label j = -ny; j <= ny; ++j)
    for (label k = -nz; k <= nz; ++k)
    {
        const vector p(i*dx, j*dx, k*dx);
        if (sqr(p.x()/a.x()) + sqr(p.y()/a.y()) + sqr(p.z()/a.z()) <= 1)
        {
            pts.append(c + p);
        }
    }
    cloud.append(sphTest::cloudAt(pts, dx, U, dropId, cloud.size()));
}

clusterAnalysis analyse(const sphParticles& c)
{
    return clusterAnalysis(c.x, c.U, c.mass, c.dropId, 2, link, dx);
}

const collisionRegime classifier{dictionary()};

word regimeOf
(
    const clusterAnalysis& ca,
    scalar dropMass,
    scalar mixing,
    bool merged,
    bool touched,
    scalar B = 0,
    scalar penetration = 0,
    const vector& axis = vector(1, 0, 0)
)
{
    return collisionRegime::names
    [
        classifier.classify
        (
            ca.clusters(), dropMass, mixing, penetration, merged, touched, B,
            axis
        )
    ];
}

} // End anonymous namespace


TEST(clusterAnalysis, twoSpheresApart)
{
    sphParticles c;
    const scalar R = 8*dx;
    addEllipsoid(c, point(-10*dx, 0, 0), vector::uniform(R), 0, vector(1, 0, 0));
    addEllipsoid(c, point(10*dx, 0, 0), vector::uniform(R), 1, vector(-1, 0, 0));
    const clusterAnalysis ca(analyse(c));

    ASSERT_EQ(ca.clusters().size(), 2);
    for (const sphCluster& cl : ca.clusters())
    {
        EXPECT_EQ(cl.nDropsIn(), 1);
        EXPECT_NEAR(cl.mass, 0.5*sum(c.mass), 1e-20);
        for (direction d = 0; d < 3; ++d)
        {
            EXPECT_NEAR(cl.semiAxes[d], R, 0.03*R);
        }
        EXPECT_NEAR(mag(cl.U), 1, 1e-12);
        EXPECT_NEAR(mag(cl.centre), 10*dx, 1e-12);
    }
    const scalar dropMass = ca.clusters()[0].mass;
    EXPECT_EQ(regimeOf(ca, dropMass, 0, false, false), "none");
    EXPECT_EQ(regimeOf(ca, dropMass, 0, false, true), "bouncing");
    EXPECT_EQ(regimeOf(ca, dropMass, 0.3, true, true, 0.0), "reflexiveSeparation");
    EXPECT_EQ(regimeOf(ca, dropMass, 0.3, true, true, 0.6), "stretchingSeparation");

    // The same two drops, parting across a collision axis along y: a sheet
    // that tore in its plane, not a reflexive separation
    const vector y(0, 1, 0);
    EXPECT_EQ(regimeOf(ca, dropMass, 0.3, true, true, 0.0, 0, y), "fragmentation");
    EXPECT_EQ(regimeOf(ca, dropMass, 0.3, true, true, 0.6, 0, y), "stretchingSeparation");
    // Parting at 40 degrees from the axis is still along it
    const vector a40(std::cos(0.698), std::sin(0.698), 0);
    EXPECT_EQ(regimeOf(ca, dropMass, 0.3, true, true, 0.0, 0, a40), "reflexiveSeparation");
    EXPECT_EQ(regimeOf(ca, dropMass, 0.3, true, true, 0.0, 0, vector(0, 0, 1)), "fragmentation");
}


TEST(clusterAnalysis, touchingSpheresAreOneClusterWithoutMixing)
{
    sphParticles c;
    const scalar R = 8*dx;
    // Surfaces 2 dx apart: linked (link length 2.6 dx), not mixed
    addEllipsoid(c, point(-9*dx, 0, 0), vector::uniform(R), 0);
    addEllipsoid(c, point(9*dx, 0, 0), vector::uniform(R), 1);
    const clusterAnalysis ca(analyse(c));

    ASSERT_EQ(ca.clusters().size(), 1);
    EXPECT_EQ(ca.clusters()[0].nDropsIn(), 2);
    EXPECT_EQ(ca.clusters()[0].nParticles, c.size());
    // The doublet is twice as long as it is wide
    EXPECT_GT(ca.clusters()[0].semiAxes.x(), 1.8*ca.clusters()[0].semiAxes.y());
    const scalar dropMass = 0.5*sum(c.mass);
    // Centres 18 dx apart, R1 + R2 = 16 dx
    const scalar pen = collisionRegime::penetration(c.x, c.mass, c.dropId, 2*R);
    EXPECT_NEAR(pen, 1 - 18.0/16.0, 0.01);
    EXPECT_EQ(regimeOf(ca, dropMass, 0, false, true, 0, pen), "flocculation");
}


TEST(clusterAnalysis, mergedHemispheresPenetrateWithoutCrossing)
{
    // Two equal drops merged into one sphere, each drop a hemisphere: no
    // particle crosses the plane x = 0, yet the centres of mass are only
    // 2 (3 R/8) apart, R = 2^(1/3) R_drop
    sphParticles c;
    const scalar R = 12*dx;
    addEllipsoid(c, point::zero, vector::uniform(R), 0);
    forAll(c.dropId, i)
    {
        c.dropId[i] = c.x[i].x() > 0;
    }
    const scalar Rdrop = R/Foam::cbrt(2.0);
    const scalar pen = collisionRegime::penetration(c.x, c.mass, c.dropId, 2*Rdrop);
    EXPECT_NEAR(pen, 1 - 0.75*R/(2*Rdrop), 0.02);
    const clusterAnalysis ca(analyse(c));
    ASSERT_EQ(ca.clusters().size(), 1);
    EXPECT_EQ(regimeOf(ca, 0.5*sum(c.mass), 0, true, true, 0, pen), "coalescence");
    // With mixing but no penetration it is coalescence too
    EXPECT_EQ(regimeOf(ca, 0.5*sum(c.mass), 0.4, true, true, 0, 0), "coalescence");
}


TEST(clusterAnalysis, mergedSphereIsCoalescence)
{
    sphParticles c;
    addEllipsoid(c, point::zero, vector::uniform(10*dx), 0);
    // Half of the particles of the merged drop belong to each drop
    forAll(c.dropId, i)
    {
        c.dropId[i] = i % 2;
    }
    const clusterAnalysis ca(analyse(c));
    ASSERT_EQ(ca.clusters().size(), 1);
    EXPECT_EQ(ca.clusters()[0].nDropsIn(), 2);
    EXPECT_EQ(regimeOf(ca, 0.5*sum(c.mass), 0.4, true, true), "coalescence");
}


TEST(clusterAnalysis, sphereWithSatellites)
{
    sphParticles c;
    addEllipsoid(c, point::zero, vector::uniform(10*dx), 0);
    const scalar bigMass = sum(c.mass);
    // Three satellites of 7 particles and one stray particle, far apart
    addEllipsoid(c, point(30*dx, 0, 0), vector::uniform(1.01*dx), 1);
    addEllipsoid(c, point(-30*dx, 0, 0), vector::uniform(1.01*dx), 1);
    addEllipsoid(c, point(0, 30*dx, 0), vector::uniform(1.01*dx), 0);
    addEllipsoid(c, point(0, 0, 30*dx), vector::uniform(0.5*dx), 0);
    const clusterAnalysis ca(analyse(c));

    ASSERT_EQ(ca.clusters().size(), 5);
    EXPECT_NEAR(ca.clusters()[0].mass, bigMass, 1e-20);
    EXPECT_EQ(ca.clusters()[1].nParticles, 7);
    EXPECT_EQ(ca.clusters()[4].nParticles, 1);

    const collisionRegime::counts n = classifier.count(ca.clusters(), 0.5*bigMass);
    EXPECT_EQ(n.nDrops, 1);
    EXPECT_EQ(n.nSatellites, 3);
    EXPECT_EQ(n.nStrays, 1);
    EXPECT_EQ(regimeOf(ca, 0.5*bigMass, 0.4, true, true), "fragmentation");

    // Every particle is in the cluster it was put in
    forAll(c.x, i)
    {
        const label k = ca.clusterOf()[i];
        EXPECT_LT(mag(c.x[i] - ca.clusters()[k].centre), 11*dx);
    }
}


TEST(clusterAnalysis, ellipsoidSemiAxes)
{
    sphParticles c;
    const vector a(14*dx, 9*dx, 6*dx);
    addEllipsoid(c, point(1e-7, 2e-7, 3e-7), a, 0);
    const clusterAnalysis ca(analyse(c));
    ASSERT_EQ(ca.clusters().size(), 1);
    const sphCluster& cl = ca.clusters()[0];
    for (direction d = 0; d < 3; ++d)
    {
        EXPECT_NEAR(cl.semiAxes[d], a[d], 0.04*a[d]) << "axis " << int(d);
    }
    // The longest axis is along x
    EXPECT_NEAR(mag(cl.axes.x() & vector(1, 0, 0)), 1, 1e-6);
}


TEST(collisionRegime, thresholdsAreChecked)
{
    sphTest::expectIOError
    (
        []
        {
            collisionRegime(sphTest::dictFromString("satelliteMassFraction 2;"));
        },
        {"'satelliteMassFraction'", "(0, 1)"}
    );
    sphTest::expectIOError
    (
        []
        {
            collisionRegime(sphTest::dictFromString("mixingThreshold -1;"));
        },
        {"'mixingThreshold'", "positive"}
    );
}
