/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    For sphModelFields -lattice: on the simple cubic lattice of unit
    spacing, with the cubic B-spline of h = hByDx and the pairwiseForce of
    range 2h, the attraction's sigma1 (pairwiseForce::latticeSums), the
    pressure offset p_off = -virial1, and the split sum of the offset acting
    as the pair force 2 p_off V^2 grad W (the SPH pressure gradient of a
    uniform p_off): the share of sigma the offset would change if the
    surface layer carried it.

\*---------------------------------------------------------------------------*/

#include "sphKernel.H"
#include "pairwiseForce.H"

#include <cstdio>

namespace
{

void writeLatticeSplit(const Foam::scalar hByDx)
{
    using namespace Foam;
    const autoPtr<sphKernel> kernel
    (
        sphKernel::New("cubicBSpline", hByDx, dictionary::null)
    );
    const scalar R = 2*hByDx;
    scalar sigma1, e1, virial1;
    surfaceTensions::pairwiseForce::latticeSums(R, 1, sigma1, e1, virial1);
    const scalar pOff = -virial1;

    // Pairs across the plane between x = 0 and x = 1, as latticeSums counts
    // the attraction's
    const label nMax = label(std::ceil(R)) + 1;
    scalar sigmaOff = 0;
    for (label a = 1; a <= nMax; ++a)
    {
        for (label b = -nMax; b <= nMax; ++b)
        {
            for (label c = -nMax; c <= nMax; ++c)
            {
                const scalar r = std::sqrt(scalar(a*a + b*b + c*c));
                sigmaOff -= a*pOff*kernel->W(r);
            }
        }
    }

    char line[256];
    std::snprintf
    (
        line, sizeof(line),
        "h/dx %.3g: sigma1 %.4f, offset %.4f, offset's split sum %.4f:"
        " %.3f of sigma", hByDx, sigma1, pOff, sigmaOff, sigmaOff/sigma1
    );
    Info<< line << endl;
}

} // End anonymous namespace
