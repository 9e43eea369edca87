// Cell-linked list against brute force, after reordering
#include "cellLinkedList.H"
#include "candidateFilter.H"
#include "testHelpers.H"
#include <gtest/gtest.h>
#include <cstring>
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

// A vector candidate filter selects what the portable one does, in the
// same order and with the same r2, bit for bit: ranges of every length
// (the masked tails), the particle itself inside and outside them
namespace
{
void expectPortable(const candidateFilter::function filter)
{
    const scalar L = 10e-6, rc = 2.6e-6;
    sphParticles cloud(sphTest::randomCloud(400, L, 3));
    const label n = cloud.size();
    std::vector<label> nbA(n + 8), nbB(n + 8);
    std::vector<scalar> r2A(n + 8), r2B(n + 8);
    label nTotal = 0;
    for (label len = 0; len <= 19; ++len)
    {
        // Ranges of lengths len, len + 1, ..., at varying starts
        label rBegin[5], rEnd[5], start = 3*len;
        for (label r = 0; r < 5; ++r)
        {
            rBegin[r] = start % (n - 30);
            rEnd[r] = rBegin[r] + (len + r) % 20;
            start += 61;
        }
        for (const label i : {rBegin[0], rBegin[2] + len/2, n - 1})
        {
            const label kA = candidateFilter::portable
            (
                cloud.x[i], i, cloud.x.cdata(), rBegin, rEnd, 5, rc*rc,
                nbA.data(), r2A.data()
            );
            const label kB = filter
            (
                cloud.x[i], i, cloud.x.cdata(), rBegin, rEnd, 5, rc*rc,
                nbB.data(), r2B.data()
            );
            ASSERT_EQ(kA, kB) << "ranges from length " << len;
            for (label k = 0; k < kA; ++k)
            {
                EXPECT_EQ(nbA[k], nbB[k]);
                EXPECT_EQ(0, std::memcmp(&r2A[k], &r2B[k], sizeof(scalar)));
                EXPECT_NE(nbA[k], i);
            }
            nTotal += kA;
        }
    }
    EXPECT_GT(nTotal, 100);
}
}

TEST(candidateFilter, avx512EqualsPortable)
{
    if (!candidateFilter::avx512Available())
    {
        GTEST_SKIP() << "no AVX-512 on this processor";
    }
    expectPortable(&candidateFilter::avx512);
}

TEST(candidateFilter, avx2EqualsPortable)
{
    if (!candidateFilter::avx2Available())
    {
        GTEST_SKIP() << "no AVX2 on this processor";
    }
    expectPortable(&candidateFilter::avx2);
}
