/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::viscosityModels::artificial

Description
    Monaghan's artificial viscosity, alpha (required) and beta (default 0).

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_artificial_H
#define viscosityModels_artificial_H

#include "viscosityModel.H"

namespace Foam
{
namespace viscosityModels
{

class artificial
:
    public viscosityModel
{
public:

    TypeName("artificial");

    explicit artificial(const dictionary& dict);
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
