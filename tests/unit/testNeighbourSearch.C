// Cell-linked list against brute force, after reordering
#include "cellLinkedList.H"
#include "testHelpers.H"
#include <gtest/gtest.h>
#include <set>
#include <vector>

using namespace Foam;

TEST(cellLinkedList, matchesBruteForce)
{
    const scalar L = 20e-6;
    const scalar rc = 2.6e-6;

    for (const label seed : {1, 7, 42})
    {
        sphParticles cloud(sphTest::randomCloud(3000, L, seed));

        cellLinkedList cll(rc);
        labelList newToOld;
        cll.build(cloud.x, newToOld);
        cloud.reorder(newToOld);

        // Sorted: a permutation, and every origId is still there once
        EXPECT_EQ(newToOld.size(), cloud.size());
        std::set<label> ids(cloud.origId.begin(), cloud.origId.end());
        EXPECT_EQ(label(ids.size()), cloud.size());

        std::vector<std::set<label>> found(cloud.size());
        cll.forEachNeighbourSerial
        (
            cloud.x,
            rc*rc,
            [&](const label i, const label j, const vector& rij, scalar r2)
            {
                EXPECT_NEAR(r2, magSqr(cloud.x[i] - cloud.x[j]), 1e-30);
                EXPECT_EQ(rij, cloud.x[i] - cloud.x[j]);
                found[i].insert(j);
            }
        );

        label nPairs = 0;
        forAll(cloud.x, i)
        {
            std::set<label> expected;
            forAll(cloud.x, j)
            {
                if (j != i && magSqr(cloud.x[i] - cloud.x[j]) < rc*rc)
                {
                    expected.insert(j);
                }
            }
            EXPECT_EQ(found[i], expected) << "particle " << i;
            nPairs += expected.size();
        }
        EXPECT_GT(nPairs, 10*cloud.size());
    }
}


TEST(cellLinkedList, threadedVisitMatchesSerial)
{
    sphParticles cloud(sphTest::randomCloud(5000, 25e-6, 3));
    cellLinkedList cll(2.6e-6);
    labelList newToOld;
    cll.build(cloud.x, newToOld);
    cloud.reorder(newToOld);

    scalarField a(cloud.size(), Zero), b(cloud.size(), Zero);
    auto sumOp = [&](scalarField& s)
    {
        return [&](const label i, const label j, const vector&, scalar r2)
        {
            s[i] += r2*j;
        };
    };
    cll.forEachNeighbour(cloud.x, sqr(2.6e-6), sumOp(a));
    cll.forEachNeighbourSerial(cloud.x, sqr(2.6e-6), sumOp(b));
    forAll(a, i)
    {
        EXPECT_EQ(a[i], b[i]);
    }
}
