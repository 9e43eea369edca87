// Shepard and MLS density re-initialisation on a linear density field
#include "densityReinitialisation.H"
#include "testHelpers.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

struct linearField
{
    const label n = 12;
    const scalar dx = 1e-6;
    sphParticles cloud;
    autoPtr<sphKernel> kernel;
    cellLinkedList cll;

    linearField()
    :
        cloud(sphTest::lattice(n, dx, 1000)),
        kernel(sphKernel::New("cubicBSpline", 1.3*dx, dictionary())),
        cll(kernel->rSupport())
    {
        labelList newToOld;
        cll.build(cloud.x, newToOld);
        cloud.reorder(newToOld);

        // rho = a + b.x, with the particle volumes dx^3
        forAll(cloud.x, i)
        {
            cloud.rho[i] = exact(cloud.x[i]);
            cloud.mass[i] = cloud.rho[i]*pow3(dx);
        }
    }

    static scalar exact(const point& x)
    {
        return 1000 + (vector(3e6, -2e6, 1e6) & x);
    }

    // A full support from every face of the lattice
    bool interior(const point& x) const
    {
        const scalar lo = kernel->rSupport();
        const scalar hi = (n - 1)*dx - lo;
        return cmptMin(x) >= lo - SMALL && cmptMax(x) <= hi + SMALL;
    }

    scalarField reinit(const word& model) const
    {
        autoPtr<densityReinitialisation> r
        (
            densityReinitialisation::New
            (
                sphTest::dictFromString("model " + model + "; interval 1;")
            )
        );
        scalarField rhoNew;
        r->correct(cloud, cll, *kernel, rhoNew);
        return rhoNew;
    }
};

} // End anonymous namespace


TEST(densityReinitialisation, MLSReproducesLinearFieldEverywhere)
{
    linearField f;
    const scalarField rho(f.reinit("MLS"));
    forAll(rho, i)
    {
        EXPECT_NEAR(rho[i], f.exact(f.cloud.x[i]), 1e-9*1000)
            << "at " << f.cloud.x[i];
    }
}


TEST(densityReinitialisation, shepardReproducesLinearFieldInInterior)
{
    linearField f;
    const scalarField rho(f.reinit("shepard"));
    label nInterior = 0;
    scalar maxSurfaceError = 0;
    forAll(rho, i)
    {
        const scalar err = mag(rho[i] - f.exact(f.cloud.x[i]));
        if (f.interior(f.cloud.x[i]))
        {
            EXPECT_LT(err, 1e-9*1000) << "at " << f.cloud.x[i];
            ++nInterior;
        }
        else
        {
            maxSurfaceError = max(maxSurfaceError, err);
        }
    }
    EXPECT_GT(nInterior, 0);
    // Only first order at the surface: not exact there (the test can fail)
    EXPECT_GT(maxSurfaceError, 1e-6);
}


TEST(densityReinitialisation, summationIsDeficientAtTheSurface)
{
    linearField f;
    const scalarField rho(f.reinit("summation"));
    // A corner particle sees about 1/8 of its kernel (and itself)
    label corner = -1;
    forAll(f.cloud.x, i)
    {
        if (mag(f.cloud.x[i]) < SMALL) corner = i;
    }
    ASSERT_GE(corner, 0);
    EXPECT_LT(rho[corner], 0.6*f.exact(f.cloud.x[corner]));
}


TEST(densityReinitialisation, shepardKeepsUniformDensity)
{
    linearField f;
    f.cloud.rho = 1000;
    f.cloud.mass = 1000*pow3(f.dx);
    const scalarField rho(f.reinit("shepard"));
    forAll(rho, i)
    {
        EXPECT_NEAR(rho[i], 1000, 1e-9);
    }
}
