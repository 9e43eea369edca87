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
//  and e, summed in registers (packs of 8 neighbours)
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
        Foam::scalarPack ux, uy, uz, rho, e;

        SPH_INLINE void addPack(const Foam::pairPack& p)
        {
            Foam::scalarPack W, F;
            kernel.WF(p, W, F);
            Foam::scalarPack fj[8];
            Foam::neighbourRecords(fd, p, fj);
            const Foam::scalarPack s =
                fj[5]*F*(dxi.x()*p.rx + dxi.y()*p.ry + dxi.z()*p.rz);
            ux += s*(fj[0] - fi.ux);
            uy += s*(fj[1] - fi.uy);
            uz += s*(fj[2] - fi.uz);
            rho += s*(fj[3] - fi.rho);
            e += s*(fj[4] - fi.e);
        }
    };

    accumulator begin(const Foam::label i) const
    {
        const Foam::scalarPack zero = {};
        return accumulator{fd, fd[i], dx[i], kernel, zero, zero, zero, zero, zero};
    }

    void end(const Foam::label i, const accumulator& a) const
    {
        dU[i] = Foam::vector
        (
            Foam::sumLanes(a.ux), Foam::sumLanes(a.uy), Foam::sumLanes(a.uz)
        );
        dRho[i] = Foam::sumLanes(a.rho);
        dE[i] = Foam::sumLanes(a.e);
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
        neighbours.gatherPacks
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
