// The kinetic energy split into the kernel-resolved flow and the particles'
// fluctuation about it
#include "kineticEnergySplit.H"
#include "sphKernel.H"
#include "testHelpers.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

const scalar dx = 1e-6;

struct split
{
    sphParticles cloud = sphTest::lattice(10, dx, 1000);
    autoPtr<sphKernel> kernel =
        sphKernel::New("cubicBSpline", 1.3*dx, dictionary());

    kineticEnergySplit operator()() const
    {
        return kineticEnergySplit::of
        (
            cloud.x, cloud.U, cloud.mass, cloud.rho, *kernel
        );
    }

    scalar kinetic() const
    {
        scalar k = 0;
        forAll(cloud.U, i)
        {
            k += 0.5*cloud.mass[i]*magSqr(cloud.U[i]);
        }
        return k;
    }
};

} // End anonymous namespace


TEST(kineticEnergySplit, aUniformVelocityIsAllResolved)
{
    split s;
    s.cloud.U = vector(1.5, -0.5, 2);
    const kineticEnergySplit k = s();
    EXPECT_NEAR(k.total, s.kinetic(), 1e-14*s.kinetic());
    EXPECT_NEAR(k.resolved, k.total, 1e-12*k.total);
    EXPECT_LT(k.fluctuation, 1e-24*k.total);
}


TEST(kineticEnergySplit, aCheckerboardIsAllFluctuation)
{
    // +U and -U on alternate lattice sites: the smallest mode the particles
    // carry, which the kernel average does not resolve
    split s;
    forAll(s.cloud.x, i)
    {
        const vector q = s.cloud.x[i]/dx;
        const label parity =
            (label(std::round(q.x())) + label(std::round(q.y()))
           + label(std::round(q.z()))) % 2;
        s.cloud.U[i] = vector(0, 0, parity ? 1 : -1);
    }
    const kineticEnergySplit k = s();
    EXPECT_NEAR(k.total, s.kinetic(), 1e-14*s.kinetic());
    EXPECT_LT(k.resolved, 1e-2*k.total);
    EXPECT_GT(k.fluctuation, 0.97*k.total);
}


TEST(kineticEnergySplit, aSmoothFlowIsResolved)
{
    // A shear flow over the lattice, u = (G z, 0, 0): exact away from the
    // surface, where the average is taken over a one-sided neighbourhood
    split s;
    forAll(s.cloud.x, i)
    {
        s.cloud.U[i] = vector(1e6*s.cloud.x[i].z(), 0, 0);
    }
    const kineticEnergySplit k = s();
    EXPECT_GT(k.resolved, 0.9*k.total);
    EXPECT_LT(k.fluctuation, 1e-2*k.total);
}


TEST(kineticEnergySplit, aCloudWithoutParticlesHasNone)
{
    split s;
    s.cloud = sphParticles();
    const kineticEnergySplit k = s();
    EXPECT_EQ(k.total, 0);
    EXPECT_EQ(k.fluctuation, 0);
}
