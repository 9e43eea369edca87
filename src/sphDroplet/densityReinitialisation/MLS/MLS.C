#include "MLS.H"
#include "addToRunTimeSelectionTable.H"

#include <Eigen/Dense>
#include <vector>

namespace Foam
{
namespace densityReinitialisations
{
    defineTypeNameAndDebug(MLS, 0);
    addToRunTimeSelectionTable(densityReinitialisation, MLS, dictionary);
}
}


Foam::densityReinitialisations::MLS::MLS(const dictionary& dict)
:
    densityReinitialisation(dict)
{}


void Foam::densityReinitialisations::MLS::correct
(
    const sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    scalarField& rhoNew
) const
{
    typedef Eigen::Matrix<double, 4, 4> Mat4;
    typedef Eigen::Matrix<double, 4, 1> Vec4;

    const label n = cloud.size();
    const scalar W0 = kernel.Wtab(0);

    // Offsets scaled by 1/h keep A well conditioned
    const scalar invH = 1.0/kernel.h();

    // beta_i = A_i^-1 e1 from the moment matrix A_i of each particle, or
    // Shepard (beta = e1/A00) where A_i is singular. A_i is summed for one
    // particle at a time and solved at its end, so no matrix per particle
    // is stored (it was the largest array of a step)
    std::vector<Vec4, Eigen::aligned_allocator<Vec4>> beta(n);

    struct momentGather
    {
        const sphParticles& cloud;
        const sphKernel& kernel;
        const scalar W0, invH;
        std::vector<Vec4, Eigen::aligned_allocator<Vec4>>& beta;

        struct accumulator
        {
            const sphParticles& cloud;
            const sphKernel& kernel;
            const scalar invH;
            Mat4 A;

            inline void add(const label j, const vector& rij, const scalar r2)
            {
                const scalar wV =
                    kernel.Wtab(r2)*cloud.mass[j]/cloud.rho[j];
                const Vec4 b
                (
                    1, -rij.x()*invH, -rij.y()*invH, -rij.z()*invH
                );
                A.noalias() += wV*b*b.transpose();
            }

            EIGEN_MAKE_ALIGNED_OPERATOR_NEW
        };

        accumulator begin(const label i) const
        {
            accumulator a{cloud, kernel, invH, Mat4::Zero()};
            a.A(0, 0) = W0*cloud.mass[i]/cloud.rho[i];
            return a;
        }

        void end(const label i, const accumulator& a) const
        {
            Eigen::FullPivLU<Mat4> lu(a.A);
            lu.setThreshold(1e-6);
            beta[i] =
                lu.rank() == 4
              ? Vec4(lu.solve(Vec4(1, 0, 0, 0)))
              : Vec4(1.0/a.A(0, 0), 0, 0, 0);
        }
    };

    neighbours.gather
    (
        cloud.x,
        kernel.rSupport2(),
        momentGather{cloud, kernel, W0, invH, beta}
    );

    rhoNew.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        rhoNew[i] = cloud.mass[i]*W0*beta[i](0);
    }

    neighbours.forEachNeighbour
    (
        cloud.x,
        kernel.rSupport2(),
        [&](const label i, const label j, const vector& rij, const scalar r2)
        {
            const scalar WMLS =
                (
                    beta[i](0)
                  - (beta[i](1)*rij.x() + beta[i](2)*rij.y()
                   + beta[i](3)*rij.z())*invH
                )*kernel.Wtab(r2);
            rhoNew[i] += cloud.mass[j]*WMLS;
        }
    );
}
