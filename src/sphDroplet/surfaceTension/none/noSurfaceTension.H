/*---------------------------------------------------------------------------*\
Class
    Foam::surfaceTensions::none

Description
    No surface force.

\*---------------------------------------------------------------------------*/

#ifndef surfaceTensions_none_H
#define surfaceTensions_none_H

#include "surfaceTension.H"

namespace Foam
{
namespace surfaceTensions
{

class none
:
    public surfaceTension
{
public:

    TypeName("none");

    explicit none(const dictionary& dict);

    virtual label nLoops() const
    {
        return 0;
    }

    virtual void addAcceleration
    (
        const sphParticles&,
        const scalarField&,
        const cellLinkedList&,
        const sphKernel&,
        vectorField&
    ) const
    {}
};

} // End namespace surfaceTensions
} // End namespace Foam

#endif
