// A pair term added as one model of its own, registered by name, that the
// fused rate loop sums without sphSystem or the loop knowing of it; and
// pairwiseForce's term, which gives the force of its own neighbour pass
#include "surfaceTension.H"
#include "sphPairTerm.H"
#include "sphSystem.H"
#include "addToRunTimeSelectionTable.H"
#include "testHelpers.H"
#include "testRateLoop.H"
#include <gtest/gtest.h>

namespace Foam
{
namespace surfaceTensions
{

//- A spring between neighbours, k W_ij x_ij, as its own term
class testSpring
:
    public surfaceTension
{
public:

    struct term
    :
        public sphPairTermOf<term>
    {
        scalar k;

        struct accumulator
        {
            scalar ax, ay, az;
        };

        accumulator begin(const label) const
        {
            return accumulator{0, 0, 0};
        }

        inline void add
        (
            accumulator& a,
            const label,
            const scalar W,
            const scalar,
            const vector& rij
        ) const
        {
            a.ax += k*W*rij.x();
            a.ay += k*W*rij.y();
            a.az += k*W*rij.z();
        }

        void end(const label, const accumulator& a, const scalar, vector& dUdt)
        const
        {
            dUdt += vector(a.ax, a.ay, a.az);
        }
    };

    term term_;

    TypeName("testSpring");

    explicit testSpring(const dictionary& dict)
    :
        surfaceTension(dict)
    {
        term_.k = dict.get<scalar>("k");
    }

    virtual label nLoops() const
    {
        return 1;
    }

    virtual const sphPairTerm* pairTerm
    (
        const sphParticles&,
        const scalarField&,
        const cellLinkedList&,
        const sphKernel&
    ) const
    {
        return &term_;
    }

    //- The same sum as its own neighbour pass
    virtual void addAcceleration
    (
        const sphParticles& cloud,
        const scalarField&,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        vectorField& dUdt
    ) const
    {
        neighbours.forEachNeighbour
        (
            cloud.x,
            kernel.rSupport2(),
            [&](const label i, const label, const vector& rij, const scalar r2)
            {
                dUdt[i] += term_.k*kernel.Wtab(r2)*rij;
            }
        );
    }
};

defineTypeNameAndDebug(testSpring, 0);
addToRunTimeSelectionTable(surfaceTension, testSpring, dictionary);

} // End namespace surfaceTensions
} // End namespace Foam


using namespace Foam;

TEST(pairTerm, aModelOfItsOwnJoinsTheRateLoop)
{
    const scalar dx = 1e-6;
    const boundBox box(vector::uniform(-1), vector::uniform(1));
    const std::string base = sphTest::sphPropertiesText("continuity");
    sphSystem with
    (
        sphTest::dictFromString
        (
            base + " surfaceTension { model testSpring; k 1e9; }"
        ),
        sphTest::lattice(8, dx, 1000), dx, box
    );
    sphSystem without
    (
        sphTest::dictFromString(base + " surfaceTension { model none; }"),
        sphTest::lattice(8, dx, 1000), dx, box
    );
    sphTest::expectRateLoopAddsSurfaceForce(with, without);
}


TEST(pairTerm, pairwiseForceIsATermOfTheLoop)
{
    // The loop run with pairwiseForce's term less the loop run without a
    // term, on the same state, is the force of its own neighbour pass
    const scalar dx = 1e-6;
    const boundBox box(vector::uniform(-1), vector::uniform(1));
    sphSystem sph
    (
        sphTest::dictFromString
        (
            sphTest::sphPropertiesText("continuity")
          + " surfaceTension { model pairwiseForce; sigma 0.0728; }"
        ),
        sphTest::lattice(8, dx, 1000), dx, box
    );
    sph.start();
    const fusedRateLoop::coefficients k{true, 0.1, 0.1, 0, 0, 0.5};
    sphParticles bare(sph.cloud());
    fusedRateLoop(bare, 0, bare.rho, sph.neighbours(), sph.kernel(), k)
        .run(noPairTerm());
    sphParticles full(sph.cloud());
    const surfaceTension& model = sph.surfaceTensionModel();
    model.pairTerm(full, full.rho, sph.neighbours(), sph.kernel())->runIn
    (
        fusedRateLoop(full, 0, full.rho, sph.neighbours(), sph.kernel(), k)
    );

    vectorField a(full.size(), Zero);
    model.addAcceleration(full, full.rho, sph.neighbours(), sph.kernel(), a);
    const scalar aMax = max(mag(a));
    EXPECT_GT(aMax, 0);
    forAll(a, i)
    {
        EXPECT_LE(mag(full.dUdt[i] - bare.dUdt[i] - a[i]), 1e-9*aMax) << i;
    }
}
