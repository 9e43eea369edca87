// Pairwise-force surface tension: calibration, conservation, potential
#include "pairwiseForce.H"
#include "pairLattice.H"
#include "sphSystem.H"
#include "sphKernel.H"
#include "testHelpers.H"
#include "mathematicalConstants.H"
#include <gtest/gtest.h>

using namespace Foam;
using surfaceTensions::pairwiseForce;
using constant::mathematical::pi;

namespace
{

const boundBox bigBox(point::uniform(-1), point::uniform(1));

// sphProperties of a Tait liquid with the pairwise force and no viscosity
std::string pairwiseText(const scalar sigma)
{
    return
        "kernel cubicBSpline; hByDx 1.3; densityTreatment continuity;"
        " densityReinitialisation { model none; interval 0; }"
        " XSPH { epsilon 0; } viscosity { model none; }"
        " internalEnergy true;"
        " equationOfState { model Tait; rho0 1000; c0 20; gamma 7; }"
        " surfaceTension { model pairwiseForce; sigma "
      + std::to_string(sigma) + "; }";
}

} // End anonymous namespace


TEST(pairwiseForce, cosineOfTheLoopIsStdCosForScalarsAndPacks)
{
    // Within 6e-15 of std::cos over the force's range (the polynomial's
    // round-off), and a pack's lanes are the scalar results bit for bit
    const label n = 100000;
    scalar worst = 0;
    label packDiffers = 0;
    for (label i = 0; i < n; i += packWidth)
    {
        scalarPack z;
        for (label l = 0; l < packWidth; ++l)
        {
            z[l] = sqr(1.5*pi*scalar(i + l)/n);
        }
        const scalarPack c = pairCosineOfSquare(z);
        for (label l = 0; l < packWidth; ++l)
        {
            const scalar cl = pairCosineOfSquare(z[l]);
            worst = max(worst, mag(cl - std::cos(std::sqrt(z[l]))));
            packDiffers += (c[l] != cl);
        }
    }
    EXPECT_LE(worst, 6e-15);
    EXPECT_EQ(packDiffers, 0);
    EXPECT_EQ(pairCosineOfSquare(scalar(0)), 1);
}


TEST(pairwiseForce, forceIsMinusTheDerivativeOfThePotential)
{
    const scalar R = 2.6e-6;
    for (const scalar r : {0.2e-6, 0.9e-6, 1.5e-6, 2.2e-6, 2.55e-6})
    {
        const scalar dr = 1e-12;
        const scalar dudr =
            (pairwiseForce::potential1(r + dr, R)
           - pairwiseForce::potential1(r - dr, R))/(2*dr);
        EXPECT_NEAR(pairwiseForce::force1(r, R), -dudr, 1e-5);
    }
    // Repulsive core, attractive tail, zero at the range
    EXPECT_GT(pairwiseForce::force1(0.2*R, R), 0);
    EXPECT_LT(pairwiseForce::force1(0.6*R, R), 0);
    EXPECT_NEAR(pairwiseForce::potential1(R*(1 - 1e-12), R), 0, 1e-15);
}


TEST(pairwiseForce, latticeCalibrationApproachesKirkwoodBuff)
{
    // Continuum limit (uniform fluid of number density n = 1/dx^3):
    // sigma = -(pi n^2/8) int_0^R r^4 F(r) dr, F = cos(3 pi r/(2R))
    const scalar R = 1;
    const label nq = 20000;
    scalar I = 0;
    for (label k = 0; k < nq; ++k)
    {
        const scalar r = (k + 0.5)*R/nq;
        I += pow4(r)*pairwiseForce::force1(r, R)*R/nq;
    }
    ASSERT_LT(I, 0);
    scalar prevErr = GREAT;
    for (const scalar dx : {0.25, 0.125, 0.0625})
    {
        scalar sigma1, e1, v1;
        pairwiseForce::latticeSums(R, dx, sigma1, e1, v1);
        const scalar continuum = -(pi/(8*pow6(dx)))*I;
        const scalar err = mag(sigma1/continuum - 1);
        EXPECT_GT(sigma1, 0);
        EXPECT_LT(e1, 0);
        EXPECT_LT(err, prevErr) << "dx " << dx;
        prevErr = err;
    }
    EXPECT_LT(prevErr, 0.05);
}


TEST(pairLattice, nearestNeighbourSpringsHaveTheirShearModuli)
{
    // Springs k (r - dx)^2/2 to the six nearest neighbours: C11 = k/dx,
    // C12 = 0, and no stiffness against simple shear (C44 = 0)
    const scalar dx = 2e-6, k = 3;
    auto psi = [&](const scalar r)
    {
        return r < 1.2*dx ? 0.5*k*sqr(r - dx) : 0;
    };
    scalar C44, Cprime;
    pairLattice::shearModuli(dx, 2, psi, C44, Cprime);
    EXPECT_NEAR(Cprime, k/(2*dx), 1e-6*k/dx);
    EXPECT_NEAR(C44, 0, 1e-6*k/dx);
}


TEST(pairwiseForce, latticeModuliScaleAsSigmaOverDx)
{
    // At a fixed h/dx and sigma the strength goes as dx^3 (the lattice sums
    // as 1/dx^4 for s = 1) and the moduli as sigma/dx
    scalar C[2][2];
    const scalar dxs[2] = {1e-5, 2e-5};
    for (label k = 0; k < 2; ++k)
    {
        const scalar dx = dxs[k];
        autoPtr<sphKernel> kernel
        (
            sphKernel::New
            (
                sphTest::dictFromString("kernel wendlandC2; hByDx 2;"), dx
            )
        );
        const scalar R = kernel->rSupport();
        scalar sigma1, e1, v1;
        pairwiseForce::latticeSums(R, dx, sigma1, e1, v1);
        const scalar s = 0.0728/sigma1;
        pairwiseForce::latticeModuli
        (
            R, dx, s, -s*v1, kernel(), C[k][0], C[k][1]
        );
    }
    for (label m = 0; m < 2; ++m)
    {
        EXPECT_GT(mag(C[0][m]), 1) << "modulus " << m;
        EXPECT_NEAR(C[1][m], 0.5*C[0][m], 1e-6*mag(C[0][m])) << "modulus " << m;
    }
}


TEST(pairwiseForce, latticeSplitEnergyIsTwiceSigma)
{
    // A slab of the lattice, cut in two: the pair energy rises by
    // 2 sigma A (checked by direct summation over a finite block)
    const scalar dx = 1e-6, R = 2.6e-6;
    scalar sigma1, e1, v1;
    pairwiseForce::latticeSums(R, dx, sigma1, e1, v1);
    EXPECT_LT(v1, 0);   // the lattice's attraction pulls inward
    const label n = 8, gap = 5;     // gap: planes of separation >= R
    auto energy = [&](const label shift)
    {
        // n x n x n block, periodic in y and z, the upper half moved by
        // shift planes along x
        scalar E = 0;
        for (label a = 0; a < n; ++a)
        for (label b = 0; b < n; ++b)
        for (label c = 0; c < n; ++c)
        for (label a2 = 0; a2 < n; ++a2)
        for (label b2 = -3; b2 <= 3; ++b2)
        for (label c2 = -3; c2 <= 3; ++c2)
        {
            if (a == a2 && b2 == 0 && c2 == 0) continue;
            const scalar xa = a*dx + (a >= n/2 ? shift*dx : 0);
            const scalar xb = a2*dx + (a2 >= n/2 ? shift*dx : 0);
            const vector d(xa - xb, b2*dx, c2*dx);
            E += 0.5*pairwiseForce::potential1(mag(d), R);
        }
        return E/(n*n);     // per column of area dx^2, one column of
                            // (b, c) stands for all
    };
    const scalar dE = energy(gap) - energy(0);
    EXPECT_NEAR(dE/sqr(dx), 2*sigma1, 1e-6*sigma1);
}


TEST(pairwiseForce, cloudConservesMomentumAndEnergy)
{
    sphParticles cloud(sphTest::randomCloud(1500, 15e-6, 7));
    sphSystem sph
    (
        sphTest::dictFromString(pairwiseText(0.0728)),
        std::move(cloud),
        1e-6,
        bigBox
    );
    sph.start();
    const sphParticles& c = sph.cloud();

    const sphTest::rateSums r(sphTest::sumRates(c));
    EXPECT_GT(r.forceScale, 0);
    EXPECT_LT(mag(r.force), 1e-12*r.forceScale);

    // The same forces and energy by brute force, from the calibration on
    // the lattice of the set-up spacing (1e-6 m)
    sphParticles cloud2(sphTest::randomCloud(1500, 15e-6, 7));
    std::string text = pairwiseText(0.0728);
    text.replace(text.find("pairwiseForce"), 13, "none");
    sphSystem noSt
    (
        sphTest::dictFromString(text), std::move(cloud2), 1e-6, bigBox
    );
    noSt.start();
    const sphParticles& c2 = noSt.cloud();
    labelList at(c.size());
    forAll(c2.origId, k)
    {
        at[c2.origId[k]] = k;
    }

    const scalar dx = 1e-6;
    const scalar R = 2*1.3e-6;
    scalar sigma1, e1, v1;
    pairwiseForce::latticeSums(R, dx, sigma1, e1, v1);
    const scalar s = 0.0728/sigma1;
    // The pressure offset -s v1 acts through the pressure gradient,
    // - sum_j m_j 2 p_off/(rho_i rho_j) grad_i W_ij, with the solver's kernel
    const scalar pOff = -s*v1;
    autoPtr<sphKernel> kernel
    (
        sphKernel::New
        (
            sphTest::dictFromString("kernel cubicBSpline; hByDx 1.3;"), 1e-6
        )
    );

    scalar U = 0, maxErr = 0, fMax = 0;
    forAll(c.x, i)
    {
        vector F(Zero);
        forAll(c.x, j)
        {
            if (i == j) continue;
            const vector rij(c.x[i] - c.x[j]);
            const scalar r = mag(rij);
            F += s*pairwiseForce::force1(r, R)*rij/r;
            U += 0.5*s*pairwiseForce::potential1(r, R);
            if (sqr(r) < kernel->rSupport2())
            {
                scalar W, Fk;
                kernel->WF(sqr(r), W, Fk);
                F -= c.mass[i]*c.mass[j]*2*pOff/(c.rho[i]*c.rho[j])*Fk*rij;
            }
        }
        const vector Fsph(c.mass[i]*(c.dUdt[i] - c2.dUdt[at[c.origId[i]]]));
        maxErr = max(maxErr, mag(Fsph - F));
        fMax = max(fMax, mag(F));
    }
    EXPECT_GT(fMax, 0);
    EXPECT_LT(maxErr, 1e-9*fMax);
    EXPECT_NEAR(sph.surfaceEnergy(), U - c.size()*s*e1, 1e-9*mag(U));
}


TEST(pairwiseForce, sigmaDefaultsToWaterAndMustBePositive)
{
    autoPtr<surfaceTension> st
    (
        surfaceTension::New
        (
            sphTest::dictFromString("surfaceTension { model pairwiseForce; }")
        )
    );
    EXPECT_EQ(st->sigma(), surfaceTension::sigmaWater);
    sphTest::expectIOError
    (
        []
        {
            surfaceTension::New
            (
                sphTest::dictFromString
                (
                    "surfaceTension { model pairwiseForce; sigma -1; }"
                )
            );
        },
        {"'sigma'", "must be"}
    );
    sphTest::expectIOError
    (
        []
        {
            surfaceTension::New
            (
                sphTest::dictFromString
                (
                    "surfaceTension { model pairwiseForce; sigma 0.07;"
                    " range 2; }"
                )
            );
        },
        {"Unknown entry 'range'", "rangeByH"}
    );
}
