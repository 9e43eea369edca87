/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::surfaceTensions::areaEnergy

Description
    Surface tension as the exact negative gradient of a discrete surface
    energy E = sigma A, A the area of the colour's interface measured by
    the particles:

        V_i = m_i/rho_i                              (particle volumes)
        g_i = sum_j V_j grad_i W_ij                  (colour gradient)
        A   = f sum_i V_i phi(|g_i|),   E = sigma A,
        phi(s) = s - delta/2 (s >= delta),  s^2/(2 delta) (s < delta),

    delta = threshold/h (the Huber function keeps E differentiable where g
    vanishes, in the bulk). With the particles' own volumes, A does not
    change under a uniform dilation (c = sum_j V_j W_ij stays about 1
    inside), so A is an area and not a count of surface particles. E
    changes with the positions and, through V, with the densities; the
    acceleration is

        m_k a_k = - dE/dx_k (at fixed V)
                = - sigma f V_k sum_j V_j H_kj (q_k - q_j),
        q_i = g_i/max(|g_i|, delta),   H = grad grad W,

    plus the pressure gradient of the continuity form with the surface
    pressure P_k = - dE/dV_k = - sigma f (phi_k - sum_j V_j F_kj q_j.r_kj):
    its work is minus the change of E through the continuity equation's
    densities, so kinetic + internal + E is the conserved total of the
    semi-discrete system (E is reported as the surface energy). With
    densityTreatment numberDensity, V = m/rho = 1/n(x) follows the positions
    and P acts through the number-density form instead,
        m_k a_k += - sum_j (V_k^2 P_k + V_j^2 P_j) grad_k W_kj,
    which is - sum_i dE/dV_i dV_i/dx_k: the force is then -dE/dx. E is
    invariant under translation and rotation: linear and angular momentum
    are conserved. A density re-initialisation changes V, and so E, at
    the steps where it acts.

    Calibration: f makes E/A = sigma on the simple cubic lattice of the
    set-up spacing filled below a lattice plane (so splitting the lattice
    costs 2 sigma per unit area), with V = dx^3, or with numberDensity the
    volumes 1/n of its layers (n dx^3 = 0.77 in the outer layer with the
    cubic B-spline at h/dx 1.3).

    The discrete area falls when particles gather in pairs (a coarser
    sampling of the same surface), so the conserved dynamics turns surface
    energy into motion by pairing them; a repulsive core, the pair
    potential u = eps (1 - r/rc)^3 (rc = coreRadius dx, eps = coreStrength
    sigma dx^2, part of E), stops the pairs at rc but not the pairing.
    Its measured behaviour is in the validation README: a candidate, not
    yet a model for production runs.

    \verbatim
        surfaceTension
        {
            model       areaEnergy;
            sigma       0.0728;     // [N/m]
            threshold   0.1;        // optional: delta h
            coreRadius  0.6;        // optional: rc/dx
            coreStrength 4;         // optional: eps/(sigma dx^2)
        }
    \endverbatim

SourceFiles
    areaEnergy.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceTensions_areaEnergy_H
#define surfaceTensions_areaEnergy_H

#include "surfaceTension.H"

namespace Foam
{
namespace surfaceTensions
{

class areaEnergy
:
    public surfaceTension
{
    //- delta h
    scalar threshold_;

    //- Radius (over dx) and strength (over sigma dx^2) of a repulsive core
    //  u = eps (1 - r/rc)^3 that keeps particles from collapsing onto
    //  each other
    scalar coreRadius_;
    scalar coreStrength_;

    //- Calibration, on the first call (the kernel is known then)
    mutable scalar factor_;
    mutable scalar rCore_;
    mutable scalar epsCore_;

    //- The fields of the energy at the current positions
    struct state
    {
        scalarField V, phi;
        vectorField q;
    };

    //- Calibrate for spacing dx
    virtual void calibrate(const scalar dx, const sphKernel& kernel) const;

    //- Volume, phi and q of every particle, for densities rho
    state evaluate
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const;


public:

    TypeName("areaEnergy");

    explicit areaEnergy(const dictionary& dict);

    //- The Huber function and its derivative
    static scalar phi(const scalar s, const scalar delta)
    {
        return s >= delta ? s - 0.5*delta : 0.5*s*s/delta;
    }

    //- sum_a V_a phi(|g_a|)/dx^2 over the layers of a half-space cubic
    //  lattice of spacing dx (the area per unit plane area before f), with
    //  V = dx^3 or (summation) the layers' 1/n
    static scalar latticeArea
    (
        const sphKernel& kernel,
        const scalar dx,
        const scalar delta,
        const bool summation = false
    );

    //- The calibration factor f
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
        return 3;
    }

    virtual void addAcceleration
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        vectorField& dUdt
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
