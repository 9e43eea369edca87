/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphSystem

Description
    The SPH discretisation of the paper (Acevedo-Malave & Garcia-Sucre 2011)
    for a liquid in vacuum: the rates of the particle cloud and their
    integration in time.

    Density, one of (entry densityTreatment):
      - continuity: Colagrossi & Landrini (2003), eqs. (9)-(12),
            drho_i/dt = rho_i sum_j (m_j/rho_j) (u_i - u_j).grad_i W_ij
        with the pressure gradient of eq. (11),
            du_i/dt = - sum_j m_j (p_i + p_j)/(rho_i rho_j) grad_i W_ij;
      - numberDensity: Tartakovsky & Meakin (2005), eqs. (5)-(8),
            n_i = sum_j W_ij, rho_i = m_i n_i,
        with the symmetric stress form of eq. (16),
            du_i/dt = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij.

    Both pair forces are antisymmetric, so mass and linear momentum are
    conserved. The internal energy follows eq. (17) with the same pair
    coefficient, so kinetic + internal energy is conserved by the
    semi-discrete system. Monaghan's artificial viscosity Pi_ij (alpha, beta)
    adds to the pair coefficient and its heat to e. XSPH (eq. 15) corrects
    the drift velocity only, so momentum is untouched:
        dx_i/dt = u_i + eps/2 sum_j m_j/rhoBar_ij (u_j - u_i) W_ij.

    Time integration: kick-drift-kick leapfrog (velocity Verlet). It is
    second order, time reversible and needs one rate evaluation per step
    (a predictor-corrector needs two), and its energy error stays bounded
    instead of drifting. The rates at the new positions use the velocity,
    density and energy predicted to the end of the step. The rates of the
    last evaluation are part of the state, so a restart reads them and the
    next first kick is the same as in an uninterrupted run.

    Optional physical models: surface tension (surfaceTension sub-dictionary,
    Foam::surfaceTension) and the laminar viscosity of Morris et al. (1997),

        du_i/dt += sum_j m_j (mu_i + mu_j)/(rho_i rho_j)
                   (r_ij . grad_i W_ij)/(r_ij^2 + 0.01 h^2) (u_i - u_j)

    with its heat in e, from viscosity { model morris; mu <Pa s>; }, or the
    same mu in the Monaghan-Cleary-Gingold pair form (model monaghanCleary)
    (Foam::viscosityModel: none, artificial, morris or monaghanCleary), and
    particle shifting after each rate evaluation (particleShifting
    sub-dictionary, Foam::particleShifting).

    Time step: dt = min(maxCo h/max(c_i(1 + 0.6 alpha) + |u_i|),
                        0.25 sqrt(h/max|a_i|),
                        0.25 sqrt(rho0 h^3/(2 pi sigma)),
                        0.125 h^2/nu).

\*---------------------------------------------------------------------------*/

#ifndef sphSystem_H
#define sphSystem_H

#include "sphParticles.H"
#include "sphKernel.H"
#include "equationOfState.H"
#include "densityReinitialisation.H"
#include "surfaceTension.H"
#include "viscosityModel.H"
#include "particleShifting.H"
#include "cellLinkedList.H"
#include "fusedRateLoop.H"
#include "boundBox.H"
#include "Enum.H"

namespace Foam
{

class sphSystem
{
public:

    //- Density treatments
    enum class densityTreatment
    {
        continuity,
        numberDensity
    };

    static const Enum<densityTreatment> densityTreatmentNames;

    //- The entries of constant/sphProperties
    static const wordList propertyNames;


private:

    // Private data

        //- The particles
        sphParticles cloud_;

        //- Models
        autoPtr<sphKernel> kernel_;
        autoPtr<equationOfState> eos_;
        autoPtr<densityReinitialisation> reinit_;
        autoPtr<surfaceTension> surfaceTension_;
        autoPtr<viscosityModel> viscosity_;
        particleShifting shifting_;

        //- Options
        densityTreatment treatment_;
        scalar xsphEpsilon_;

        bool internalEnergy_;

        //- Neighbour search
        cellLinkedList neighbours_;

        //- The rate loop's packed neighbour data, kept between steps
        fusedRateLoop::workspace rateWorkspace_;

        //- Particles outside this box are removed
        boundBox domain_;

        //- Steps taken since the start of the run (restart continues it)
        label stepIndex_;

        //- Particles removed so far, and their mass
        label nRemoved_;
        scalar massRemoved_;

        //- Pair visits of all neighbour loops of the last step (a gather
        //  visits each pair from both sides)
        label nPairs_;

        //- Pair visits of one neighbour loop at the current positions
        label lastLoopPairs_;

        //- The surface tension's pressure offset against the liquid's
        //  stiffness has been reported
        bool offsetReported_;


    // Private member functions

        //- Bin and sort the cloud by cell
        void updateNeighbours();

        //- Pressure of the equation of state plus the surface-tension
        //  model's constant offset
        scalar eosPressure(const scalar rho, const scalar e) const
        {
            return eos_->p(rho, e) + surfaceTension_->pressureOffset();
        }

        //- Report a surface-tension pressure offset against rho0 c0^2, and
        //  warn when the liquid is too soft for its calibration
        void reportPressureOffset();

        //- Rates at the current positions from the state predicted half
        //  a step ahead, f + halfDt df/dt (each term formed where it is
        //  used, so that no predicted copy of the cloud is held); the
        //  predicted density, or for numberDensity the summation m n
        tmp<scalarField> evaluateRates(const scalar halfDt);

        //- Rates of the current state (the number-density form also
        //  updates rho)
        void computeCurrentRates();

        //- Remove the particles outside the domain; return how many
        label removeOutside();

        //- Re-initialise the density and re-evaluate the rates
        void reinitialiseDensity();


public:

    // Constructors

        //- Construct from constant/sphProperties, the initial cloud, the
        //  particle spacing and the domain
        sphSystem
        (
            const dictionary& sphDict,
            sphParticles&& cloud,
            const scalar dx,
            const boundBox& domain
        );


    // Member functions

        //- Prepare a fresh start: neighbours, initial density (number
        //  density form) and the first rates
        void start();

        //- Prepare a restart: the cloud holds the rates already
        void restart(const label stepIndex);

        //- Advance one step of dt: the steps below, in order
        void evolve(const scalar dt);


    // The steps of a kick-drift-kick step, in the order they are taken

        //- Advance U, e and (continuity) rho by halfDt with the current rates
        void kick(const scalar halfDt);

        //- Move the particles by dt with the XSPH-corrected velocity
        void drift(const scalar dt);

        //- Remove the particles outside the domain, and bin and sort the
        //  cloud by cell
        void searchNeighbours();

        //- Rates at the velocity, energy and density predicted halfDt on,
        //  to the end of the step (and the shift, particleShifting)
        void computeRates(const scalar halfDt);

        //- Move the particles by the shift of the rate evaluation, and
        //  correct their fields
        void shiftParticles();

        //- Count the step, and re-initialise the density when it is due
        void endStep();


    // Time step

        //- Stable time step for the acoustic Courant number maxCo
        scalar stableDeltaT(const scalar maxCo) const;


    // Fields and removal

        //- Pressure of the current density and energy
        tmp<scalarField> pressure() const;

        //- Width of the halo of another processor's particles that the
        //  owned particles' step depends on: a kernel support for each
        //  chained pass (the rates with the shifting, the
        //  re-initialisation)
        scalar haloWidth() const;

        //- Drop the halo copies of other processors' particles and rebuild
        //  the neighbour list of the owned ones
        void dropHalo();

        //- Surface energy of the surface-tension model [J] (0 without a
        //  potential)
        scalar surfaceEnergy() const;

        //- Remove the particles not flagged to keep, reporting the reason;
        //  return how many
        label removeParticles(const boolList& keepFlags, const word& reason);


    // Access

        const sphParticles& cloud() const
        {
            return cloud_;
        }

        sphParticles& cloud()
        {
            return cloud_;
        }

        const sphKernel& kernel() const
        {
            return *kernel_;
        }

        const equationOfState& eos() const
        {
            return *eos_;
        }

        const cellLinkedList& neighbours() const
        {
            return neighbours_;
        }

        label stepIndex() const
        {
            return stepIndex_;
        }

        label nRemoved() const
        {
            return nRemoved_;
        }

        scalar massRemoved() const
        {
            return massRemoved_;
        }

        label nPairs() const
        {
            return nPairs_;
        }

        densityTreatment treatment() const
        {
            return treatment_;
        }

        //- Monaghan's linear artificial viscosity coefficient
        scalar alpha() const
        {
            return viscosity_->alpha();
        }

        //- Laminar dynamic viscosity [Pa s] (0 without)
        scalar mu() const
        {
            return viscosity_->mu();
        }

        //- The laminar viscosity plus the equivalent of the artificial one
        //  in 3D, rho0 alpha c0 h/10 (Monaghan 2005) [Pa s]
        scalar effectiveMu() const
        {
            return viscosity_->effectiveMu(eos_->rho0(), eos_->c0(), kernel_->h());
        }

        //- Surface tension of the surface-tension model [N/m] (0 without)
        scalar sigma() const
        {
            return surfaceTension_->sigma();
        }

        //- The surface-tension model
        const surfaceTension& surfaceTensionModel() const
        {
            return *surfaceTension_;
        }
};

} // End namespace Foam

#endif
