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
