#include "particleShifting.H"
#include "sphDictionaryCheck.H"
#include "sphOperators.H"

#include "alignedAllocator.H"

Foam::particleShifting::particleShifting(const dictionary& sphDict)
:
    coefficient_(0),
    threshold_(0.1),
    fieldCorrection_(true)
{
    const dictionary* dictPtr = sphDict.findDict("particleShifting");
    if (dictPtr)
    {
        const dictionary& dict = *dictPtr;
        sphTools::checkKeywords
        (
            dict, {"coefficient", "freeSurfaceThreshold", "fieldCorrection"}
        );
        coefficient_ = sphTools::getPositive(dict, "coefficient");
        threshold_ =
            sphTools::getPositiveOrDefault(dict, "freeSurfaceThreshold", 0.1);
        fieldCorrection_ = dict.getOrDefault<bool>("fieldCorrection", true);
        Info<< "Particle shifting: A = " << coefficient_
            << ", free surface where |grad C| h > " << threshold_
            << (fieldCorrection_ ? ", fields corrected" : "") << endl;
    }
}


Foam::shiftingTerm::shiftingTerm()
:
    c_(nullptr),
    gradC_(nullptr),
    a_(0),
    gradCMax2_(0),
    W0_(0),
    correct_(false),
    ownColour_(false)
{}


const Foam::shiftingTerm& Foam::particleShifting::term
(
    const sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    const bool modelKeepsColour
) const
{
    const label n = cloud.size();
    const scalar h = kernel.h();
    shiftingTerm& t = term_;
    t.a_ = coefficient_*sqr(h);
    t.gradCMax2_ = sqr(threshold_/h);
    t.W0_ = kernel.Wtab(0);
    t.correct_ = fieldCorrection_;
    t.ownColour_ = !modelKeepsColour;

    t.fd_.resize(n);
    #pragma omp parallel for schedule(static)
    for (label j = 0; j < n; ++j)
    {
        const vector& U = cloud.U[j];
        t.fd_[j] = shiftingTerm::fieldData
        {
            U.x(), U.y(), U.z(), cloud.rho[j], cloud.e[j],
            cloud.mass[j]/cloud.rho[j]
        };
    }

    // The first evaluation (or a model that left the cache empty) takes
    // the colour of the present positions
    if (!cloud.colourCached())
    {
        scalarField V(n);
        forAll(V, i)
        {
            V[i] = t.fd_[i].V;
        }
        sphTools::colourAndGradient
        (
            cloud.x, V, neighbours, kernel, cloud.colour, cloud.gradColour
        );
    }
    t.c_ = cloud.colour.data();
    t.gradC_ = cloud.gradColour.data();

    t.dx_.setSize(n);
    t.dU_.setSize(fieldCorrection_ ? n : 0);
    t.dRho_.setSize(fieldCorrection_ ? n : 0);
    t.dE_.setSize(fieldCorrection_ ? n : 0);
    return t;
}


void Foam::particleShifting::apply
(
    sphParticles& cloud,
    const bool correctDensity
) const
{
    const shiftingTerm& t = term_;
    const label n = cloud.size();
    if (t.dx_.size() != n)
    {
        FatalErrorInFunction
            << "The shift of " << t.dx_.size() << " particles applied to "
            << n << exit(FatalError);
    }
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cloud.x[i] += t.dx_[i];
        if (t.correct_)
        {
            cloud.U[i] += t.dU_[i];
            cloud.e[i] += t.dE_[i];
            if (correctDensity)
            {
                cloud.rho[i] += t.dRho_[i];
            }
        }
    }
}
