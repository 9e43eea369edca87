/*---------------------------------------------------------------------------*\
Class
    Foam::densityReinitialisations::shepard

Description
    Zeroth-order (Shepard) corrected summation:

        rho_i = sum_j m_j W_ij / sum_j (m_j/rho_j) W_ij

    It reproduces a constant density exactly, also at a free surface, and a
    linear one where the neighbourhood is symmetric.

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisations_shepard_H
#define densityReinitialisations_shepard_H

#include "densityReinitialisation.H"

namespace Foam
{
namespace densityReinitialisations
{

class shepard
:
    public densityReinitialisation
{
public:

    TypeName("shepard");

    explicit shepard(const dictionary& dict);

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
