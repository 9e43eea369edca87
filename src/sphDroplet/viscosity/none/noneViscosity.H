/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::viscosityModels::noneViscosity

Description
    No viscosity (an artificialViscosity sub-dictionary may still add
    Monaghan's term).

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_noneViscosity_H
#define viscosityModels_noneViscosity_H

#include "viscosityModel.H"

namespace Foam
{
namespace viscosityModels
{

class noneViscosity
:
    public viscosityModel
{
public:

    TypeName("none");

    explicit noneViscosity(const dictionary& dict);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
