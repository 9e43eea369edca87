/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::surfaceTensions::colourVariation

Description
    Surface tension as the exact negative gradient of E = sigma A, A the
    total variation of the particles' colour field measured on a background
    grid that moves with the centre of mass:

        c(y) = sum_j V_j W(y - x_j),   V_j = m_j/rho_j,
        G_k  = grad c(y_k) = sum_j V_j grad W(y_k - x_j),
        y_k  = xBar + (k + 1/2) Delta      (xBar: centre of mass),
        A    = f Delta^3 sum_k psi(|G_k|),

    psi the Huber function of areaEnergy (threshold delta = threshold/h) of
    |G| - delta0 (zero below the dead zone delta0 = deadZone/h).
    By the coarea formula the integral of |grad c| is the mean area of the
    level sets of c between 0 and 1: a geometric area of the smoothed
    body, not a sum over the particles, so it does not fall when the
    particles of a layer sample it more sparsely, which is how the particle
    measure of areaEnergy loses its area. The grid is only a quadrature:
    E is a function of the positions and volumes alone, and the force is its
    gradient,

        D_j = dE/dx_j (grid fixed) = - sigma f Delta^3 V_j sum_k H_kj q_k,
        m_j a_j = - D_j + (m_j/M) sum_i D_i      (the grid follows xBar),
        q_k = psi'(|G_k|) G_k/|G_k|,   H = grad grad W(y_k - x_j),

    plus the surface pressure P_j = - dE/dV_j through the continuity form,
    as areaEnergy (or the number-density form with numberDensity). The
    grid's following the centre of mass makes E invariant under
    translation, so linear momentum is conserved exactly; the grid is not
    invariant under rotation, so angular momentum is conserved to the
    quadrature's error. f makes E/A = sigma on the half-space cubic lattice
    of the set-up spacing.

    With levels (a b), G_k = S'(c_k) grad c(y_k), S' = 1 from c = 1 - a to
    a and falling smoothly to 0 at 1 - b and b: E is then the mean area of
    the level sets of c between 1 - b and b only, which lie in the surface
    layer, so the bulk's disorder (c near 1) carries neither energy nor
    force. The chain rule through c adds
    S''(c_k) (q_k . grad c_k) grad W to the force and W to the pressure.

    \verbatim
        surfaceTension
        {
            model       colourVariation;
            sigma       0.0728;     // [N/m]
            gridSpacing 0.5;        // optional: Delta/dx (f is that of
                                    // the nearest dx/m, m integer); a
                                    // finer grid has less quadrature
                                    // damping (validation README)
            threshold   0.01;       // optional: delta h
            deadZone    0;          // optional: delta0 h, below which
                                    // |grad c| costs nothing
            levels      (0.8 0.95); // optional: measure only the level
                                    // sets of c from 1 - b to b
            kernel      cubicBSpline; // optional, with hByDx: the colour's
            hByDx       2;          // own kernel (default: the solver's)
        }
    \endverbatim

SourceFiles
    colourVariation.C
    colourVariationCalibration.C

See also
    colourGridRows.H (the grid's two passes), colourKernelShape.H

\*---------------------------------------------------------------------------*/

#ifndef surfaceTensions_colourVariation_H
#define surfaceTensions_colourVariation_H

#include "surfaceTension.H"
#include "areaEnergy.H"
#include "colourGridRows.H"
#include "sphPairTerm.H"

namespace Foam
{
namespace surfaceTensions
{

class colourVariation
:
    public surfaceTension
{
public:

    //- The force as a term of the rate loop: the grid's part a_i (found
    //  before the loop) and the surface pressure's pair sum
    //  - sum_j c_ij F x_ij, c the continuity (or number-density) form
    struct term
    :
        public sphPairTermOf<term>
    {
        bool numberDensity;
        const scalar* V;
        const scalar* P;
        const scalar* m;
        const scalar* rho;
        const vector* a;

        struct accumulator
        {
            scalar Vi, Pi, mi, rhoi;
            vector s;
        };

        accumulator begin(const label i) const
        {
            return accumulator{V[i], P[i], m[i], rho[i], Zero};
        }

        inline void add
        (
            accumulator& acc,
            const label j,
            const scalar,
            const scalar F,
            const vector& xij
        ) const
        {
            acc.s += surfacePressureCoefficient
            (
                numberDensity, acc.Vi, V[j], acc.Pi, P[j], acc.mi, m[j],
                acc.rhoi, rho[j]
            )*F*xij;
        }

        void end
        (
            const label i,
            const accumulator& acc,
            const scalar,
            vector& dUdt
        ) const
        {
            dUdt += a[i] - acc.s;
        }
    };

private:

    //- Delta/dx, delta h and delta0 h
    scalar gridSpacing_;
    scalar threshold_;
    scalar deadZone_;

    //- The level sets measured, a and b (b = 0: all of them)
    scalar levelA_;
    scalar levelB_;

    //- S'(c) and S''(c): S' = 1 from 1 - a to a, and 0 below 1 - b and
    //  above b, joined by the smootherstep (1 and 0 without levels); its
    //  symmetry about 1/2 puts the mean level where the flat surface has it
    inline void window(const scalar c, scalar& S1, scalar& S2) const
    {
        const scalar l = levelB_ - levelA_;
        const scalar t = levelB_ > 0 ? (mag(c - 0.5) - (levelA_ - 0.5))/l : 0;
        if (t <= 0)
        {
            S1 = 1;
            S2 = 0;
            return;
        }
        if (t >= 1)
        {
            S1 = S2 = 0;
            return;
        }
        S1 = 1 - pow3(t)*(10 - 15*t + 6*sqr(t));
        S2 = -sign(c - 0.5)*30*sqr(t)*sqr(1 - t)/l;
    }

    //- The colour's own kernel (entries kernel and hByDx), if given: a
    //  wider one has less of the lattice's ripple in its gradient
    dictionary kernelDict_;
    mutable autoPtr<sphKernel> ownKernel_;

    //- The colour's kernel: its own, or the solver's
    const sphKernel& colourKernel(const sphKernel& kernel) const
    {
        return ownKernel_.valid() ? ownKernel_() : kernel;
    }

    //- psi(s) = phi(max(s - delta0, 0)), phi the Huber function of
    //  threshold delta, and q = psi'(|g|) g/|g|
    inline scalar psiOf(const scalar s) const
    {
        return areaEnergy::phi(max(s - delta0_, scalar(0)), delta_);
    }
    inline vector qOf(const vector& g) const
    {
        const scalar s = mag(g);
        return s > delta0_ ? (min((s - delta0_)/delta_, scalar(1))/s)*g : Zero;
    }

    //- Calibration, on the first call
    mutable scalar factor_;
    mutable scalar delta_;
    mutable scalar delta0_;
    mutable scalar gridD_;

    //- The colour kernel's closed forms (set by the calibration)
    mutable colourKernelShape shape_;

    //- The term's fields at the current positions: V, P and the grid's
    //  acceleration
    mutable scalarField termV_;
    mutable scalarField termP_;
    mutable vectorField termA_;
    mutable term term_;

    //- The grid and its fields at the current positions
    struct state
    :
        public colourGrid
    {
        scalarField V;
        scalarField psi;
        scalarField qx, qy, qz; // S' psi'(|G|) G/|G|
        scalarField s2;     // S'' psi'(|G|) G/|G| . grad c (levels only)
    };

    virtual void calibrate(const scalar dx, const sphKernel& kernel) const;

    //- Grid, psi and q, for densities rho
    state evaluate
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const sphKernel& kernel
    ) const;

public:

    TypeName("colourVariation");

    explicit colourVariation(const dictionary& dict);

    //- dE/dx at a fixed grid (Dx) and the surface pressure P = - dE/dV
    //  (public for sphModelFields' split of the forces)
    void gradients
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const sphKernel& kernel,
        vectorField& Dx,
        scalarField& P
    ) const;

    //- Delta^3 sum psi(|G|)/dx^2 for the half-space cubic lattice of
    //  spacing dx with V = dx^3, per unit plane area, less the ripple
    //  inside (the area before f), with the kernel's closed form and psi
    scalar latticeArea
    (
        const scalar rS,
        const scalar dx,
        const scalar Delta
    ) const;

    scalar factor() const
    {
        return factor_;
    }

    virtual bool serialOnly() const
    {
        return true;
    }

    virtual label nLoops() const
    {
        return 1;
    }

    //- The grid's passes are not neighbour loops: the term adds none
    virtual label nTermLoops() const
    {
        return 0;
    }

    virtual const sphPairTerm* pairTerm
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;

    //- The surface pressure P, which acts as a pressure in the momentum
    //  equation, is part of the mechanical pressure
    virtual void addPressure
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        scalarField& p
    ) const;

    virtual scalar surfaceEnergy
    (
        const sphParticles& cloud,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;
};

} // End namespace surfaceTensions
} // End namespace Foam

#endif
