/*---------------------------------------------------------------------------*\
Class
    Foam::densityReinitialisations::summation

Description
    The paper's eq. (13): rho_i = sum_j m_j W_ij (self included). Near a free
    surface the kernel is truncated and the density drops, which with the
    paper's tension branch gives a strong cohesive pressure.

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisations_summation_H
#define densityReinitialisations_summation_H

#include "densityReinitialisation.H"

namespace Foam
{
namespace densityReinitialisations
{

class summation
:
    public densityReinitialisation
{
public:

    TypeName("summation");

    explicit summation(const dictionary& dict);

    virtual label nLoops() const
    {
        return 1;
    }

    virtual void correct
    (
        const sphParticles& cloud,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        scalarField& rhoNew
    ) const;
};

} // End namespace densityReinitialisations
} // End namespace Foam

#endif
