/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::equationOfState

Description
    Abstract base class of the equations of state p(rho, e) of the liquid.

    Dictionary (sub-dictionary equationOfState of constant/sphProperties):
    \verbatim
        equationOfState
        {
            model   MieGruneisen;   // or Tait
            ...                     // the model's coefficients, SI units
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef equationOfState_H
#define equationOfState_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class equationOfState
{
protected:

    //- Reference density [kg/m^3]
    scalar rho0_;


public:

    TypeName("equationOfState");

    declareRunTimeSelectionTable
    (
        autoPtr,
        equationOfState,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit equationOfState(const dictionary& dict);


    // Selectors

        //- Select from the equationOfState sub-dictionary (entry model)
        static autoPtr<equationOfState> New(const dictionary& dict);


    virtual ~equationOfState() = default;


    // Member functions

        //- Reference density
        scalar rho0() const
        {
            return rho0_;
        }

        //- Pressure [Pa] from density [kg/m^3] and internal energy [J/kg]
        virtual scalar p(const scalar rho, const scalar e) const = 0;

        //- Sound speed [m/s], sqrt(dp/drho)
        virtual scalar c(const scalar rho, const scalar e) const = 0;

        //- Reference sound speed at rho0 [m/s], for the time step
        scalar c0() const
        {
            return c(rho0_, 0);
        }
};

} // End namespace Foam

#endif
