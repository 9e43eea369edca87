/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::fusedRateLoop

Description
    The rate evaluation of the cloud as one gather over the pairs: the
    pressure gradient (continuity form, eq. 11, or number-density form,
    eq. 16), Monaghan's artificial viscosity, the Morris and
    Monaghan-Cleary-Gingold laminar viscosities with their heat, the
    continuity equation, XSPH, and a model's pair term (Foam::sphPairTerm),
    all from one kernel evaluation per pair, summed in registers for
    particle i, 8 neighbours at a time (cellLinkedList::gatherPacks): each
    lane of a pack sums every 8th neighbour and the lanes are added at the
    end of the particle. The options are template parameters, so the inner
    loop has no branch on them. It writes dUdt, drhodt, dedt, dxXSPH and (continuity)
    the number density n of the cloud.

SourceFiles
    fusedRateLoopI.H

\*---------------------------------------------------------------------------*/

#ifndef fusedRateLoop_H
#define fusedRateLoop_H

#include "sphParticles.H"
#include "sphKernel.H"
#include "cellLinkedList.H"
#include "alignedAllocator.H"

namespace Foam
{

class fusedRateLoop
{
public:

    //- The coefficients of the built-in terms
    struct coefficients
    {
        bool continuity;
        scalar alpha, beta;     // artificial viscosity
        scalar twoMuMorris;     // 2 mu of Morris' form
        scalar xiMu;            // 2(d + 2) mu of Monaghan-Cleary-Gingold
        scalar xsphEpsilon;
    };

    //- What the loop needs of particle j, packed in one cache line
    struct alignas(64) pairData
    {
        scalar ux, uy, uz;
        scalar rho;
        scalar pTerm;     // p (continuity) or p/rho^2 (number density)
        scalar c;
        scalar m;
        scalar invRho;
    };

    //- The packed data kept between evaluations by the loop's owner: at
    //  1e6 particles it is 64 MB, whose allocation each step would cost
    //  its zeroing and page faults
    typedef alignedVector<pairData> workspace;

private:

    sphParticles& cloud_;
    const scalar halfDt_;
    const scalarField& rho_;
    const cellLinkedList& neighbours_;
    const sphKernel& kernel_;
    coefficients coeffs_;
    workspace* workspace_;

    template<bool Continuity, bool Viscous, bool XSPH, class Term>
    label loop(const Term& term) const;

public:

    //- The loop over the cloud, sorted by the neighbour list, with the
    //  velocity predicted half a step ahead, U + halfDt dUdt (of the
    //  cloud's last rates), and the predicted density rho; p and c of the
    //  cloud are set; the packed data in ws if given
    fusedRateLoop
    (
        sphParticles& cloud,
        const scalar halfDt,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        const coefficients& coeffs,
        workspace* ws = nullptr
    )
    :
        cloud_(cloud),
        halfDt_(halfDt),
        rho_(rho),
        neighbours_(neighbours),
        kernel_(kernel),
        coeffs_(coeffs),
        workspace_(ws)
    {}

    //- Evaluate the rates with the term; the number of pairs visited
    template<class Term>
    label run(const Term& term) const;
};

} // End namespace Foam

#endif
