/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::surfaceTension

Description
    Abstract base class of the surface-tension models: an acceleration added
    to the particles from a surface tension sigma given in N/m.

    \verbatim
        surfaceTension
        {
            model   csf;        // none | csf | pairwiseForce | areaEnergy | colourVariation
            sigma   0.0728;     // [N/m]
        }
    \endverbatim

    Without the sub-dictionary, or with model none, there is no surface
    force: cohesion then comes only from the tension branch of the equation
    of state, as in the paper.

\*---------------------------------------------------------------------------*/

#ifndef surfaceTension_H
#define surfaceTension_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphParticles.H"
#include "cellLinkedList.H"
#include "sphKernel.H"
#include "mathematicalConstants.H"

namespace Foam
{

class sphPairTerm;

class surfaceTension
{
protected:

    //- Surface tension [N/m]
    scalar sigma_;

    //- Spacing of the set-up lattice [m], 0 if not given (a model that
    //  calibrates on it then takes the cloud's at its first call); from
    //  the set-up, so that a restart calibrates as the start did
    scalar spacing_;

    //- sigma from the dictionary, > 0; water (sigmaWater) if not given
    static scalar readSigma(const dictionary& dict);

    //- The set-up spacing, or without it the cube root of the cloud's
    //  mean particle volume
    scalar spacing(const sphParticles& cloud, const scalarField& rho) const;

    //- Calibrated (once, at the first call)
    mutable bool calibrated_;

    //- The solver's densities are the summation m n (densityTreatment
    //  numberDensity), not those of the continuity equation
    bool numberDensity_;

    //- The coefficient c of a surface pressure P = -dE/dV between k and j,
    //  m_k a_k -= m_k c Ft r_kj: the continuity form's pressure gradient,
    //  or with the summation density the number-density form, so that its
    //  work is minus the change of E through the volumes V = m/rho
    static inline scalar surfacePressureCoefficient
    (
        const bool numberDensity,
        const scalar Vk, const scalar Vj,
        const scalar Pk, const scalar Pj,
        const scalar mk, const scalar mj,
        const scalar rhok, const scalar rhoj
    )
    {
        return
            numberDensity
          ? (Vk*Vk*Pk + Vj*Vj*Pj)/mk
          : mj*(Pk + Pj)/(rhok*rhoj);
    }

    //- Calibrate for the spacing dx: a model that calibrates overrides it
    virtual void calibrate(const scalar dx, const sphKernel& kernel) const
    {}

    //- Calibrate on the set-up spacing if not yet done; false when the
    //  spacing is not known yet (then prepare() calibrates on the cloud)
    bool calibrated(const sphKernel& kernel) const;

public:

    //- Water at 20 C [N/m], the default of the physical models
    static constexpr scalar sigmaWater = 0.0728;

    TypeName("surfaceTension");

    declareRunTimeSelectionTable
    (
        autoPtr,
        surfaceTension,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit surfaceTension(const dictionary& dict);

    //- Select from the surfaceTension sub-dictionary (none if absent),
    //  for the particle spacing dx of the set-up (0: not known)
    static autoPtr<surfaceTension> New
    (
        const dictionary& sphDict,
        const scalar dx = 0
    );

    virtual ~surfaceTension() = default;

    scalar sigma() const
    {
        return sigma_;
    }

    //- Tell the model that the densities are the summation m n, so that
    //  a force through the densities takes the number-density form
    void setNumberDensity(const bool numberDensity)
    {
        numberDensity_ = numberDensity;
    }

    //- Prepare for the rates of the cloud: calibrate (once) on the set-up
    //  spacing, or without it on the cloud's, before the pressures are
    //  evaluated
    void prepare
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const sphKernel& kernel
    ) const;

    //- The model's limit of the time step for density rho0 and smoothing
    //  length h: the capillary wave limit 0.25 sqrt(rho0 h^3/(2 pi sigma))
    virtual scalar maxDeltaT(const scalar rho0, const scalar h) const
    {
        return sigma_ > 0
            ? 0.25*std::sqrt(rho0*pow3(h)/(2*constant::mathematical::pi*sigma_))
            : GREAT;
    }

    //- Constant added to the equation of state's pressure [Pa]
    virtual scalar pressureOffset() const
    {
        return 0;
    }

    //- Neighbour loops of addAcceleration (for pair counts)
    virtual label nLoops() const = 0;

    //- The model's term of the rate loop (Foam::sphPairTerm), prepared for the
    //  cloud sorted by the neighbour list with densities rho, so that the
    //  loop sums it with its own kernel evaluations; nullptr for a model
    //  that adds its acceleration after the loop (addAcceleration)
    virtual const sphPairTerm* pairTerm
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const
    {
        return nullptr;
    }

    //- Each rate evaluation leaves the colour and its gradient of its
    //  positions in the cloud's cache (sphParticles::colour, gradColour)
    virtual bool refreshesColourCache() const
    {
        return false;
    }

    //- Neighbour loops of pairTerm's preparation (for pair counts)
    virtual label nTermLoops() const
    {
        return 0;
    }

    //- Its surface energy or pressure is a sum over pairs that the
    //  processors of a parallel run do not yet split: serial runs only
    virtual bool serialOnly() const
    {
        return false;
    }

    //- Add the surface-tension acceleration to dUdt, for the cloud sorted
    //  by the neighbour list, with densities rho: by default the pair
    //  term's own gather (a model without a term overrides it)
    virtual void addAcceleration
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        vectorField& dUdt
    ) const;

    //- Potential (surface) energy of the model [J], for the energy
    //  balance; 0 for a model without a potential
    virtual scalar surfaceEnergy
    (
        const sphParticles& cloud,
        const cellLinkedList& neighbours,
        const sphKernel& kernel
    ) const
    {
        return 0;
    }

    //- Add the model's part of the mechanical pressure (a pair force's
    //  virial) to p; none for a body-force model
    virtual void addPressure
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        scalarField& p
    ) const
    {}
};

} // End namespace Foam

#endif
