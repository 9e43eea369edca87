#include "csfTerm.H"
#include "sphOperators.H"

Foam::csfTerm::csfTerm()
:
    kernel_(nullptr),
    W0_(0),
    fSigma_(0),
    depthCorrection_(false)
{}


void Foam::csfTerm::prepare
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    const scalar nMin,
    const scalar fSigma,
    const bool depthCorrection
)
{
    kernel_ = &kernel;
    W0_ = kernel.Wtab(0);
    fSigma_ = fSigma;
    depthCorrection_ = depthCorrection;

    const label n = cloud.size();
    scalarField V(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        V[i] = cloud.mass[i]/rho[i];
    }

    // Outward normals: minus the gradient of the colour c = sum_j V_j W_ij
    sphTools::colourAndGradient(cloud.x, V, neighbours, kernel, c_, nrm_);
    nd_.resize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        nrm_[i] = -nrm_[i];
        const scalar m = mag(nrm_[i]);
        normalData& d = nd_[i];
        if (m > nMin)
        {
            const vector nHat(nrm_[i]/m);
            d = normalData{nHat.x(), nHat.y(), nHat.z(), V[i]};
        }
        else
        {
            d = normalData{0, 0, 0, 0};
        }
    }
}


void Foam::csfTerm::addAcceleration
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    vectorField& dUdt
) const
{
    gatherTerm(*this, cloud.x, neighbours, *kernel_, rho, dUdt);
}
