/*---------------------------------------------------------------------------*\
Class
    Foam::densityReinitialisations::MLS

Description
    The paper's eq. (14): first-order moving-least-squares re-initialisation
    (Dilts 1999; Colagrossi & Landrini 2003):

        rho_i = sum_j m_j W^MLS_ij,   W^MLS_ij = beta_i . (1, x_j - x_i) W_ij
        beta_i = A_i^-1 (1, 0, 0, 0),
        A_i = sum_j W_ij V_j (1, x_j - x_i)(1, x_j - x_i)^T,  V_j = m_j/rho_j

    It reproduces a linear density field exactly, also next to a free
    surface. Where A_i is singular (a particle with too few neighbours in
    too few directions) the Shepard value is used. A_i is solved with Eigen.

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisations_MLS_H
#define densityReinitialisations_MLS_H

#include "densityReinitialisation.H"

namespace Foam
{
namespace densityReinitialisations
{

class MLS
:
    public densityReinitialisation
{
public:

    TypeName("MLS");

    explicit MLS(const dictionary& dict);

    virtual label nLoops() const
    {
        return 2;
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
