/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    Elastic constants of the simple cubic lattice whose pairs interact
    through a pair potential psi(r): the strain energy per volume of the
    homogeneously deformed lattice, and its shear moduli from central
    differences of it. A cold SPH liquid held together by pair forces keeps
    such a shear stiffness, which a capillary flow has to overcome.

\*---------------------------------------------------------------------------*/

#ifndef pairLattice_H
#define pairLattice_H

#include "tensor.H"

namespace Foam
{
namespace pairLattice
{

//- Energy per volume of the lattice of spacing dx deformed by A, its
//  pairs within nMax dx along each axis interacting through psi(r)
template<class Psi>
scalar strainEnergy
(
    const tensor& A,
    const scalar dx,
    const label nMax,
    const Psi& psi
)
{
    scalar e = 0;
    for (label a = -nMax; a <= nMax; ++a)
    {
        for (label b = -nMax; b <= nMax; ++b)
        {
            for (label c = -nMax; c <= nMax; ++c)
            {
                if (a == 0 && b == 0 && c == 0) continue;
                e += 0.5*psi(mag(A & (dx*vector(a, b, c))));
            }
        }
    }
    return e/pow3(dx);
}


//- The shear moduli [Pa]: C44 from the simple shear x += gamma y, and
//  C' = (C11 - C12)/2 from the pure shear (1 + g, 1 - g, 1)
template<class Psi>
void shearModuli
(
    const scalar dx,
    const label nMax,
    const Psi& psi,
    scalar& C44,
    scalar& Cprime
)
{
    const scalar g = 1e-3;
    const scalar e0 = strainEnergy(tensor::I, dx, nMax, psi);
    const tensor S(0, g, 0, 0, 0, 0, 0, 0, 0);
    const tensor T(g, 0, 0, 0, -g, 0, 0, 0, 0);
    C44 =
    (
        strainEnergy(tensor::I + S, dx, nMax, psi) - 2*e0
      + strainEnergy(tensor::I - S, dx, nMax, psi)
    )/sqr(g);
    // e = (C11 - C12) g^2 under the pure shear
    Cprime =
    (
        strainEnergy(tensor::I + T, dx, nMax, psi) - 2*e0
      + strainEnergy(tensor::I - T, dx, nMax, psi)
    )/(4*sqr(g));
}

} // End namespace pairLattice
} // End namespace Foam

#endif
