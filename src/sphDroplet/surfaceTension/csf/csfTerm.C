#include "csfTerm.H"
#include "sphOperators.H"

Foam::csfTerm::csfTerm()
:
    c_(nullptr),
    gradC_(nullptr),
    kernel_(nullptr),
    W0_(0),
    fSigma_(0),
    depthCorrection_(false),
    lagged_(false)
{}


void Foam::csfTerm::prepare
(
    const sphParticles& cloud,
    const scalarField& rho,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    const scalar nMin,
    const scalar fSigma,
    const bool depthCorrection,
    const bool lagged
)
{
    kernel_ = &kernel;
    W0_ = kernel.Wtab(0);
    fSigma_ = fSigma;
    depthCorrection_ = depthCorrection;
    lagged_ = lagged;

    const label n = cloud.size();
    scalarField V(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        V[i] = cloud.mass[i]/rho[i];
    }

    // Outward normals: minus the gradient of the colour c = sum_j V_j W_ij,
    // of the present positions unless the cache holds the last step's
    scalarField& c = cloud.colour;
    vectorField& gradC = cloud.gradColour;
    if (!lagged || !cloud.colourCached())
    {
        sphTools::colourAndGradient(cloud.x, V, neighbours, kernel, c, gradC);
    }
    c_ = c.data();
    gradC_ = gradC.data();

    nd_.resize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const vector nrm(-gradC[i]);
        const scalar m = mag(nrm);
        normalData& d = nd_[i];
        if (m > nMin)
        {
            const vector nHat(nrm/m);
            d = normalData{nHat.x(), nHat.y(), nHat.z(), V[i]};
        }
        else
        {
            d = normalData{0, 0, 0, -V[i]};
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
