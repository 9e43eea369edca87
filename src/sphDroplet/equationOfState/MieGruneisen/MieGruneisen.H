/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::equationsOfState::MieGruneisen

Description
    The paper's Mie-Grueneisen form (eqs. 18-19, after Liu & Liu 2003), with
    mu = rho/rho0 - 1:

        p = A1 mu + A2 mu^2 + A3 mu^3      mu > 0   (compression)
        p = C1 mu + C2 mu^2                mu <= 0  (tension)

    The paper prints the tension branch as C1 mu + C2 mu; its C2 is zero, so
    the two readings agree. Liu & Liu's quadratic term is used here.
    The paper has no energy term, so p does not depend on e.

    \verbatim
        equationOfState
        {
            model   MieGruneisen;
            rho0    1000;       // [kg/m^3]
            A1      2.20e9;     // [Pa]
            A2      9.54e9;     // [Pa]
            A3      1.46e10;    // [Pa]
            C1      2.20e9;     // [Pa]
            C2      0;          // [Pa]
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef equationsOfState_MieGruneisen_H
#define equationsOfState_MieGruneisen_H

#include "equationOfState.H"

namespace Foam
{
namespace equationsOfState
{

class MieGruneisen
:
    public equationOfState
{
    scalar A1_, A2_, A3_, C1_, C2_;

public:

    TypeName("MieGruneisen");

    explicit MieGruneisen(const dictionary& dict);

    virtual ~MieGruneisen() = default;

    virtual scalar p(const scalar rho, const scalar e) const;

    virtual scalar c(const scalar rho, const scalar e) const;
};

} // End namespace equationsOfState
} // End namespace Foam

#endif
