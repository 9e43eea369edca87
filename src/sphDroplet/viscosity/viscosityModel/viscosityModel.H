/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::viscosityModel

Description
    Abstract base class of the viscosity models. A model is a set of
    coefficients that the SPH pair loop applies (the loop is compiled once
    for all models, so no virtual call sits in it):
      - Monaghan's artificial viscosity Pi_ij with alpha and beta;
      - a laminar viscosity mu [Pa s], in the pair form of Morris et al.
        (1997) or of Monaghan, Cleary & Gingold (monaghanCleary).

    \verbatim
        viscosity
        {
            model   morris;     // none | artificial | morris | monaghanCleary
            mu      1.0e-3;     // [Pa s] (morris, monaghanCleary; water if
                                // not given)
        }
        viscosity
        {
            model   artificial;
            alpha   0.1;
            beta    0;
        }
    \endverbatim

    A separate artificialViscosity { alpha; beta; } sub-dictionary (the
    paper's cases) adds Monaghan's term to a none or morris model, as a
    small stabilising term; with model artificial, give alpha and beta in
    one place only.

SourceFiles
    viscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModel_H
#define viscosityModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class viscosityModel
{
protected:

    scalar alpha_;
    scalar beta_;
    scalar mu_;

    //- Read Monaghan's alpha (required) and beta (default 0), both >= 0
    static void readAlphaBeta
    (
        const dictionary& dict,
        scalar& alpha,
        scalar& beta
    );

    //- Read mu (> 0), or water (muWater) if not given
    static scalar readMu(const dictionary& dict);


public:

    //- Water at 20 C [Pa s], the default of morris
    static constexpr scalar muWater = 1.0e-3;

    TypeName("viscosityModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        viscosityModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    viscosityModel();

    //- Select from the viscosity and artificialViscosity sub-dictionaries
    //  of sphProperties (artificial from artificialViscosity when there is
    //  no viscosity sub-dictionary)
    static autoPtr<viscosityModel> New(const dictionary& sphDict);

    virtual ~viscosityModel() = default;

    //- Monaghan's linear and quadratic coefficients
    scalar alpha() const
    {
        return alpha_;
    }

    scalar beta() const
    {
        return beta_;
    }

    //- Laminar dynamic viscosity [Pa s] (0 without)
    scalar mu() const
    {
        return mu_;
    }

    //- The model's limit of the time step for density rho0 and smoothing
    //  length h: the explicit diffusion limit 0.125 h^2/nu
    scalar maxDeltaT(const scalar rho0, const scalar h) const
    {
        return mu_ > 0 ? 0.125*sqr(h)*rho0/mu_ : GREAT;
    }

    //- Laminar viscosity of the Morris pair term [Pa s] (0 without)
    virtual scalar morrisMu() const
    {
        return 0;
    }

    //- Laminar viscosity of the Monaghan-Cleary-Gingold pair term [Pa s]
    virtual scalar monaghanClearyMu() const
    {
        return 0;
    }

    //- The dynamic viscosity of the model for Re and Oh: mu plus the
    //  equivalent of the artificial viscosity in 3D, rho alpha c h/10
    scalar effectiveMu(const scalar rho, const scalar c, const scalar h) const
    {
        return mu_ + rho*alpha_*c*h/10;
    }
};

} // End namespace Foam

#endif
