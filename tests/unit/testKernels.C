// Kernel normalisation (eq. 2), derivative and the interpolation table
#include "sphKernel.H"
#include "mathematicalConstants.H"
#include "vector.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

// 4 pi int_0^R f(r) r^2 dr by composite Simpson
template<class F>
scalar radialIntegral(const F& f, const scalar R, const label n = 4000)
{
    const scalar dr = R/n;
    scalar s = 0;
    for (label k = 0; k <= n; ++k)
    {
        const scalar r = k*dr;
        const scalar w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        s += w*f(r)*r*r;
    }
    return 4*constant::mathematical::pi*s*dr/3;
}

class kernelTest : public ::testing::TestWithParam<const char*> {};

} // End anonymous namespace


TEST_P(kernelTest, normalisedToOne)
{
    for (const scalar h : {1e-6, 1.87e-6, 1e-3})
    {
        autoPtr<sphKernel> W(sphKernel::New(GetParam(), h, dictionary()));
        const scalar integral =
            radialIntegral([&](scalar r){ return W->W(r); }, W->rSupport());
        EXPECT_NEAR(integral, 1.0, 1e-10) << GetParam() << " h = " << h;
        EXPECT_EQ(W->W(1.0001*W->rSupport()), 0);
    }
}


TEST_P(kernelTest, derivativeMatchesFiniteDifference)
{
    const scalar h = 2e-6;
    autoPtr<sphKernel> W(sphKernel::New(GetParam(), h, dictionary()));
    for (scalar q = 0.05; q < 1.99; q += 0.0731)
    {
        const scalar r = q*h;
        const scalar d = 1e-6*h;
        const scalar fd = (W->W(r + d) - W->W(r - d))/(2*d);
        EXPECT_NEAR(W->dWdr(r), fd, 1e-6*mag(W->dWdr(0.5*h)))
            << GetParam() << " q = " << q;
        EXPECT_LE(W->dWdr(r), 0) << "kernel must decrease, q = " << q;
    }
}


TEST_P(kernelTest, secondDerivativeMatchesFiniteDifference)
{
    const scalar h = 2e-6;
    autoPtr<sphKernel> W(sphKernel::New(GetParam(), h, dictionary()));
    const scalar scale = mag(W->d2Wdr2(0));
    ASSERT_GT(scale, 0);
    for (scalar q = 0.05; q < 1.99; q += 0.0731)
    {
        const scalar r = q*h;
        const scalar d = 1e-6*h;
        const scalar fd = (W->dWdr(r + d) - W->dWdr(r - d))/(2*d);
        EXPECT_NEAR(W->d2Wdr2(r), fd, 1e-6*scale)
            << GetParam() << " q = " << q;
    }
    EXPECT_EQ(W->d2Wdr2(1.0001*W->rSupport()), 0);
}


TEST_P(kernelTest, gradientIntegralIsZeroAndMomentIsMinusOne)
{
    // int grad W dV = 0 by symmetry; int x_a dW/dx_a dV = -1 (integration
    // by parts of the normalisation): (4 pi / 3) int r dW/dr r^2 dr = -1
    const scalar h = 1e-6;
    autoPtr<sphKernel> W(sphKernel::New(GetParam(), h, dictionary()));
    const scalar moment =
        radialIntegral([&](scalar r){ return r*W->dWdr(r)/3; }, W->rSupport());
    EXPECT_NEAR(moment, -1.0, 1e-9);
}


TEST_P(kernelTest, tableMatchesAnalytic)
{
    const scalar h = 1.5e-6;
    autoPtr<sphKernel> W(sphKernel::New(GetParam(), h, dictionary()));
    const scalar W0 = W->W(0);
    const scalar F0 = mag(W->dWdr(0.5*h))/(0.5*h);
    for (scalar q = 0; q < 2; q += 0.00937)
    {
        const scalar r = q*h;
        scalar Wt, Ft;
        W->WF(r*r, Wt, Ft);
        EXPECT_NEAR(Wt, W->W(r), 1e-7*W0) << "q = " << q;
        if (q > 0.01)
        {
            EXPECT_NEAR(Ft, W->dWdr(r)/r, 1e-6*F0) << "q = " << q;
        }
    }
    scalar Wt, Ft;
    W->WF(W->rSupport2()*1.01, Wt, Ft);
    EXPECT_EQ(Wt, 0);
    EXPECT_EQ(Ft, 0);
}


TEST_P(kernelTest, latticeSumIsNearOne)
{
    // sum_j W_ij dx^3 on a cubic lattice, h = 1.3 dx
    const scalar dx = 1e-6;
    autoPtr<sphKernel> W(sphKernel::New(GetParam(), 1.3*dx, dictionary()));
    scalar s = 0;
    for (label i = -4; i <= 4; ++i)
    for (label j = -4; j <= 4; ++j)
    for (label k = -4; k <= 4; ++k)
    {
        s += W->W(dx*Foam::sqrt(scalar(i*i + j*j + k*k)))*pow3(dx);
    }
    EXPECT_NEAR(s, 1.0, 0.01) << GetParam();
}


TEST_P(kernelTest, halfSpaceDepthInvertsTheHalfSpaceColour)
{
    // Colour at height -d of the half space z < 0, by direct quadrature:
    // the sphere of radius r meets it in the area 2 pi r (r + d), |d| < r
    const scalar h = 2e-6;
    autoPtr<sphKernel> W(sphKernel::New(GetParam(), h, dictionary()));
    for (const scalar d : {-1.5*h, -0.4*h, 0.0, 0.3*h, 0.9*h, 1.6*h})
    {
        const scalar C = radialIntegral
        (
            [&](scalar r)
            {
                const scalar a = (r > 0) ? min(max(d, -r), r)/r : 0;
                return W->W(r)*0.5*(1 + a);
            },
            W->rSupport()
        );
        EXPECT_NEAR(W->halfSpaceDepth(C), d, 1e-4*h) << GetParam() << " d = " << d;
    }
    EXPECT_EQ(W->halfSpaceDepth(0.5), 0);
    EXPECT_EQ(W->halfSpaceDepth(1.01), W->rSupport());
    EXPECT_EQ(W->halfSpaceDepth(-0.01), -W->rSupport());
}


TEST_P(kernelTest, halfSpaceDepthOfLatticeLayers)
{
    // The outer layer of a cubic lattice filling z < 0 in cells of dx lies
    // at the depth dx/2: its colour gives that depth to 0.1 dx. (Deeper
    // layers have colours within the lattice sum's 1% of 1, where the
    // depth is ill-determined; csf weights them by their small |grad c|.)
    const scalar dx = 1e-6;
    autoPtr<sphKernel> W(sphKernel::New(GetParam(), 1.3*dx, dictionary()));
    const scalar depth = 0.5*dx;
    scalar C = 0;
    for (label i = -4; i <= 4; ++i)
    for (label j = -4; j <= 4; ++j)
    for (label l = 0; l <= 6; ++l)
    {
        const vector r(i*dx, j*dx, (l + 0.5)*dx - depth);
        C += W->W(mag(r))*pow3(dx);
    }
    EXPECT_NEAR(W->halfSpaceDepth(C), depth, 0.1*dx) << GetParam();
}


INSTANTIATE_TEST_SUITE_P
(
    sph,
    kernelTest,
    ::testing::Values("cubicBSpline", "wendlandC2")
);


TEST(cubicBSpline, handValues)
{
    // W(0) = 1/(pi h^3); W(h) = 1/(4 pi h^3); dW/dr(h) = -3/(4 pi h^4)
    const scalar h = 1e-6;
    autoPtr<sphKernel> W(sphKernel::New("cubicBSpline", h, dictionary()));
    const scalar pi = constant::mathematical::pi;
    EXPECT_NEAR(W->W(0), 1/(pi*pow3(h)), 1e-12/(pi*pow3(h)));
    EXPECT_NEAR(W->W(h), 0.25/(pi*pow3(h)), 1e-12/(pi*pow3(h)));
    EXPECT_NEAR(W->dWdr(h), -0.75/(pi*pow4(h)), 1e-12/(pi*pow4(h)));
    EXPECT_EQ(W->rSupport(), 2*h);
}
