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
            model   csf;        // none | csf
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

namespace Foam
{

class surfaceTension
{
protected:

    //- Surface tension [N/m]
    scalar sigma_;

public:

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

    //- Select from the surfaceTension sub-dictionary (none if absent)
    static autoPtr<surfaceTension> New(const dictionary& sphDict);

    virtual ~surfaceTension() = default;

    scalar sigma() const
    {
        return sigma_;
    }

    //- Neighbour loops of addAcceleration (for pair counts)
    virtual label nLoops() const = 0;

    //- Add the surface-tension acceleration to dUdt, for the cloud sorted
    //  by the neighbour list, with densities rho
    virtual void addAcceleration
    (
        const sphParticles& cloud,
        const scalarField& rho,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        vectorField& dUdt
    ) const = 0;
};

} // End namespace Foam

#endif
