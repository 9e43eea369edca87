/*---------------------------------------------------------------------------*\
Class
    Foam::densityReinitialisations::none

Description
    No density re-initialisation.

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisations_none_H
#define densityReinitialisations_none_H

#include "densityReinitialisation.H"

namespace Foam
{
namespace densityReinitialisations
{

class none
:
    public densityReinitialisation
{
public:

    TypeName("none");

    explicit none(const dictionary& dict);

    virtual label nLoops() const
    {
        return 0;
    }

    virtual void correct
    (
        const sphParticles& cloud,
        const cellLinkedList&,
        const sphKernel&,
        scalarField& rhoNew
    ) const
    {
        rhoNew = cloud.rho;
    }
};

} // End namespace densityReinitialisations
} // End namespace Foam

#endif
