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


namespace
{

//- What the field correction needs of particle j
struct alignas(64) fieldData
{
    Foam::scalar ux, uy, uz, rho, e, V;
};

//- dx_i . grad f_i = sum_j V_j (f_j - f_i) dx_i . grad_i W_ij for U, rho
//  and e, summed in registers
struct correctionGather
{
    const fieldData* __restrict__ fd;
    const Foam::vector* __restrict__ dx;
    const Foam::sphKernel& kernel;
    Foam::vectorField& dU;
    Foam::scalarField& dRho;
    Foam::scalarField& dE;

    struct accumulator
    {
        const fieldData* __restrict__ fd;
        const fieldData& fi;
        const Foam::vector dxi;
        const Foam::sphKernel& kernel;
        Foam::scalar ux, uy, uz, rho, e;

        inline void add
        (
            const Foam::label j,
            const Foam::vector& rij,
            const Foam::scalar r2
        )
        {
            Foam::scalar W, F;
            kernel.WF(r2, W, F);
            const fieldData& fj = fd[j];
            const Foam::scalar s = fj.V*F*(dxi & rij);
            ux += s*(fj.ux - fi.ux);
            uy += s*(fj.uy - fi.uy);
            uz += s*(fj.uz - fi.uz);
            rho += s*(fj.rho - fi.rho);
            e += s*(fj.e - fi.e);
        }
    };

    accumulator begin(const Foam::label i) const
    {
        return accumulator{fd, fd[i], dx[i], kernel, 0, 0, 0, 0, 0};
    }

    void end(const Foam::label i, const accumulator& a) const
    {
        dU[i] = Foam::vector(a.ux, a.uy, a.uz);
        dRho[i] = a.rho;
        dE[i] = a.e;
    }
};

} // End anonymous namespace


void Foam::particleShifting::shift
(
    sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    const vectorField* givenGradC
) const
{
    if (!active())
    {
        return;
    }
    const label n = cloud.size();
    const scalar h = kernel.h();
    scalarField V(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        V[i] = cloud.mass[i]/cloud.rho[i];
    }
    vectorField ownGradC;
    if (!givenGradC)
    {
        ownGradC = sphTools::colourGradient(cloud.x, V, neighbours, kernel);
    }
    const vectorField& gradC = givenGradC ? *givenGradC : ownGradC;

    // At the free surface grad C is along the normal: no shift there
    const scalar a = coefficient_*sqr(h);
    vectorField dx(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        dx[i] = (mag(gradC[i])*h <= threshold_) ? -a*gradC[i] : vector::zero;
    }

    if (fieldCorrection_)
    {
        alignedVector<fieldData> fd(n);
        #pragma omp parallel for schedule(static)
        for (label j = 0; j < n; ++j)
        {
            const vector& U = cloud.U[j];
            fd[j] =
                fieldData{U.x(), U.y(), U.z(), cloud.rho[j], cloud.e[j], V[j]};
        }
        vectorField dU(n);
        scalarField dRho(n), dE(n);
        neighbours.gather
        (
            cloud.x,
            kernel.rSupport2(),
            correctionGather{fd.data(), dx.cdata(), kernel, dU, dRho, dE}
        );
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            cloud.U[i] += dU[i];
            cloud.rho[i] += dRho[i];
            cloud.e[i] += dE[i];
        }
    }
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        cloud.x[i] += dx[i];
    }
}
