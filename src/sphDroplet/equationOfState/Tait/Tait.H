/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::equationsOfState::Tait

Description
    Tait (Cole) equation of state for weakly compressible SPH (Monaghan 1994;
    Batchelor 1967), with a sound speed that is chosen rather than physical:

        p = rho0 c0^2/gamma ((rho/rho0)^gamma - 1)
        c = c0 (rho/rho0)^((gamma - 1)/2)

    With the optional entry pMin (<= 0, in Pa) the pressure is clipped,
    p = max(p, pMin): pMin 0 carries no tension. The sound speed is Tait's.

    \verbatim
        equationOfState
        {
            model   Tait;
            rho0    998;    // [kg/m^3]
            c0      50;     // [m/s], >= 10 times the largest speed
            gamma   7;
            pMin    0;      // optional [Pa], <= 0: default no clipping
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef equationsOfState_Tait_H
#define equationsOfState_Tait_H

#include "equationOfState.H"

namespace Foam
{
namespace equationsOfState
{

class Tait
:
    public equationOfState
{
    scalar c0_, gamma_, B_;

    //- Lowest pressure [Pa] (entry pMin), and whether it was given
    bool clip_;
    scalar pMin_;

public:

    TypeName("Tait");

    explicit Tait(const dictionary& dict);

    virtual ~Tait() = default;

    virtual scalar p(const scalar rho, const scalar e) const;

    virtual scalar c(const scalar rho, const scalar e) const;
};

} // End namespace equationsOfState
} // End namespace Foam

#endif
