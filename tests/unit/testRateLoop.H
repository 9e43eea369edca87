// Shared check of the unit tests: a model's pair term in the rate loop
#ifndef testRateLoop_H
#define testRateLoop_H

#include "sphSystem.H"
#include <gtest/gtest.h>

namespace sphTest
{

using namespace Foam;

//- Started on the same cloud, the rates of `with` less those of `without`
//  (no surface force) are with's surface-tension model's acceleration as
//  its own neighbour pass computes it: its term joined the rate loop
inline void expectRateLoopAddsSurfaceForce(sphSystem& with, sphSystem& without)
{
    with.start();
    without.start();
    const sphParticles& cloud = with.cloud();
    vectorField a(cloud.size(), Zero);
    with.surfaceTensionModel().addAcceleration
    (
        cloud, cloud.rho, with.neighbours(), with.kernel(), a
    );
    const scalar aMax = max(mag(a));
    EXPECT_GT(aMax, 0);
    forAll(a, i)
    {
        ASSERT_EQ(cloud.origId[i], without.cloud().origId[i]);
        const vector d(cloud.dUdt[i] - without.cloud().dUdt[i]);
        EXPECT_LE(mag(d - a[i]), 1e-9*aMax) << i;
    }
}

} // End namespace sphTest

#endif
