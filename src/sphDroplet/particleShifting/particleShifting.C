#include "particleShifting.H"
#include "sphDictionaryCheck.H"
#include "sphOperators.H"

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


void Foam::particleShifting::shift
(
    sphParticles& cloud,
    const cellLinkedList& neighbours,
    const sphKernel& kernel
) const
{
    if (!active())
    {
        return;
    }
    const scalar h = kernel.h();
    const scalarField V(cloud.mass/cloud.rho);
    const vectorField gradC
    (
        sphTools::colourGradient(cloud.x, V, neighbours, kernel)
    );

    // At the free surface grad C is along the normal: no shift there
    const scalar a = coefficient_*sqr(h);
    vectorField dx(gradC.size(), Zero);
    forAll(gradC, i)
    {
        if (mag(gradC[i])*h <= threshold_)
        {
            dx[i] = -a*gradC[i];
        }
    }

    if (fieldCorrection_)
    {
        // dx_i . grad f_i = sum_j V_j (f_j - f_i) dx_i . grad_i W_ij
        vectorField dU(dx.size(), Zero);
        scalarField dRho(dx.size(), Zero), dE(dx.size(), Zero);
        neighbours.forEachNeighbour
        (
            cloud.x,
            kernel.rSupport2(),
            [&](const label i, const label j, const vector& rij, const scalar r2)
            {
                scalar W, F;
                kernel.WF(r2, W, F);
                const scalar s = V[j]*F*(dx[i] & rij);
                dU[i] += s*(cloud.U[j] - cloud.U[i]);
                dRho[i] += s*(cloud.rho[j] - cloud.rho[i]);
                dE[i] += s*(cloud.e[j] - cloud.e[i]);
            }
        );
        cloud.U += dU;
        cloud.rho += dRho;
        cloud.e += dE;
    }
    cloud.x += dx;
}
