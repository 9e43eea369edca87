// Both branches of the Mie-Grueneisen EOS (eqs. 18-19) and Tait, by hand
#include "equationOfState.H"
#include "testHelpers.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

autoPtr<equationOfState> paperEOS()
{
    return equationOfState::New
    (
        sphTest::dictFromString
        (
            "model MieGruneisen; rho0 1000; A1 2.20e9; A2 9.54e9;"
            " A3 1.46e10; C1 2.20e9; C2 0;"
        )
    );
}

} // End anonymous namespace


TEST(MieGruneisen, compressionBranch)
{
    autoPtr<equationOfState> eos(paperEOS());
    // mu = 0.01: 2.2e9*0.01 + 9.54e9*1e-4 + 1.46e10*1e-6 = 22968600 Pa
    EXPECT_NEAR(eos->p(1010, 0), 22968600.0, 1e-4);
    // c^2 = (A1 + 2 A2 mu + 3 A3 mu^2)/rho0 = 2395180 m^2/s^2
    EXPECT_NEAR(eos->c(1010, 0), Foam::sqrt(2395180.0), 1e-9);
}


TEST(MieGruneisen, tensionBranch)
{
    autoPtr<equationOfState> eos(paperEOS());
    // mu = -0.01: C1 mu = -2.2e7 Pa
    EXPECT_NEAR(eos->p(990, 0), -2.2e7, 1e-4);
    EXPECT_NEAR(eos->c(990, 0), Foam::sqrt(2.2e6), 1e-9);
    // Continuous at rho0, and independent of e (the paper has no e term)
    EXPECT_EQ(eos->p(1000, 0), 0);
    EXPECT_EQ(eos->p(1010, 123.0), eos->p(1010, 0));
    EXPECT_NEAR(eos->c0(), 1483.2396974191326, 1e-9);
}


TEST(MieGruneisen, quadraticTensionTerm)
{
    autoPtr<equationOfState> eos
    (
        equationOfState::New
        (
            sphTest::dictFromString
            (
                "model MieGruneisen; rho0 1000; A1 1e9; A2 0; A3 0;"
                " C1 1e9; C2 5e9;"
            )
        )
    );
    // mu = -0.1: 1e9*(-0.1) + 5e9*0.01 = -5e7 Pa
    EXPECT_NEAR(eos->p(900, 0), -5e7, 1e-3);
}


TEST(Tait, handValues)
{
    autoPtr<equationOfState> eos
    (
        equationOfState::New
        (
            sphTest::dictFromString("model Tait; rho0 1000; c0 10; gamma 7;")
        )
    );
    // B = rho0 c0^2/gamma = 14285.714...; p = B (1.01^7 - 1)
    EXPECT_NEAR(eos->p(1010, 0), 1030.5050301001436, 1e-9);
    EXPECT_NEAR(eos->p(990, 0), -970.4950299001441, 1e-9);
    EXPECT_NEAR(eos->c(1000, 0), 10, 1e-12);
    // c = c0 (rho/rho0)^3 for gamma = 7
    EXPECT_NEAR(eos->c(1010, 0), 10.30301, 1e-9);
}


namespace
{

autoPtr<equationOfState> tait(const std::string& extra = "")
{
    return equationOfState::New
    (
        sphTest::dictFromString("model Tait; rho0 1000; c0 10; gamma 7;" + extra)
    );
}

//- int_a^b p/rho^2 drho by Simpson's rule (n intervals): the change of the
//  internal energy that de/dt = (p/rho^2) drho/dt gives
scalar simpson
(
    const equationOfState& eos,
    const scalar a,
    const scalar b,
    const label n
)
{
    const scalar h = (b - a)/n;
    scalar s = 0;
    for (label k = 0; k <= n; ++k)
    {
        const scalar r = a + k*h;
        const scalar w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        s += w*eos.p(r, 0)/sqr(r);
    }
    return s*h/3;
}

} // End anonymous namespace


TEST(Tait, pMinClipsTheTensionOnly)
{
    autoPtr<equationOfState> plain(tait());
    autoPtr<equationOfState> clipped(tait(" pMin -500;"));
    // Tait gives -970.5 Pa at 990 and -492.6 Pa at 995 kg/m^3
    EXPECT_EQ(clipped->p(990, 0), -500);
    EXPECT_GT(plain->p(995, 0), -500);
    EXPECT_EQ(clipped->p(995, 0), plain->p(995, 0));
    EXPECT_EQ(clipped->p(1010, 0), plain->p(1010, 0));
    EXPECT_EQ(clipped->c(990, 0), plain->c(990, 0));
    // pMin 0: no tension at all, the rest state unchanged
    autoPtr<equationOfState> noTension(tait(" pMin 0;"));
    EXPECT_EQ(noTension->p(990, 0), 0);
    EXPECT_EQ(noTension->p(1000, 0), 0);
    EXPECT_EQ(noTension->p(1010, 0), plain->p(1010, 0));
}


TEST(Tait, clippedInternalEnergyIsTheIntegralOfPOverRhoSquared)
{
    // Tait: e(rho) = B/rho0 [((rho/rho0)^(gamma-1) - 1)/(gamma-1)
    // + rho0/rho - 1]; below rhoc = rho0 (1 + pMin/B)^(1/gamma), where
    // the clip acts, e goes on as e(rhoc) + pMin (1/rhoc - 1/rho)
    const scalar rho0 = 1000, gamma = 7, B = rho0*100/gamma;
    auto eTait = [&](const scalar rho)
    {
        return B/rho0*((std::pow(rho/rho0, gamma - 1) - 1)/(gamma - 1) + rho0/rho - 1);
    };
    for (const scalar pMin : {-500.0, 0.0})
    {
        autoPtr<equationOfState> eos(tait(" pMin " + std::to_string(pMin) + ";"));
        const scalar rhoc = rho0*std::pow(1 + pMin/B, 1/gamma);
        for (const scalar rho : {960.0, 985.0, 1000.0, 1020.0})
        {
            scalar e = eTait(rho);
            scalar eNum = simpson(eos(), rho0, rho, 2000);
            if (rho < rhoc)
            {
                // Either side of the kink at rhoc
                e = eTait(rhoc) + pMin*(1/rhoc - 1/rho);
                eNum =
                    simpson(eos(), rho0, rhoc, 2000)
                  + simpson(eos(), rhoc, rho, 2000);
            }
            EXPECT_NEAR(eNum, e, 1e-9*B/rho0) << pMin << ' ' << rho;
        }
    }
    // pMin 0: a density deficit stores no energy
    EXPECT_EQ(simpson(tait(" pMin 0;")(), 1000, 970, 100), 0);
}


TEST(Tait, pMinMustBeFiniteAndNotPositive)
{
    for (const std::string bad : {"10", "1e-3"})
    {
        sphTest::expectIOError([&]{ tait(" pMin " + bad + ";"); }, {"pMin"});
    }
}
