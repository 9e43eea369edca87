/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Description
    sphModelFields' writing of per-particle values as fields of the written
    cloud, the selection of the case's surface tension model by its type,
    and the pair factor of the solver's pressure gradient.

\*---------------------------------------------------------------------------*/

#ifndef sphModelFieldsWrite_H
#define sphModelFieldsWrite_H

#include "Time.H"
#include "IOField.H"
#include "cloud.H"
#include "sphSystem.H"

namespace Foam
{

//- Write values of the cloud in neighbour-list order as a field of the
//  written cloud: written[i] is the particle's index in the written cloud
template<class Type>
void writeField
(
    const Time& runTime,
    const word& name,
    const labelList& written,
    const List<Type>& values
)
{
    IOField<Type> field
    (
        IOobject
        (
            name,
            runTime.timeName(),
            cloud::prefix/"sphCloud",
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        values.size()
    );
    forAll(values, k)
    {
        field[written[k]] = values[k];
    }
    field.write();
}


//- The case's surface tension model if it is a Model, else null
template<class Model>
const Model* modelOf(const sphSystem& sph)
{
    return dynamic_cast<const Model*>(&sph.surfaceTensionModel());
}


//- The pair factor of sphSystem's pressure gradient for pressures pi, pj:
//  the force on i from j is - m_i m_j factor grad_i W_ij
inline scalar pressurePair
(
    const bool continuity,
    const scalar pi,
    const scalar pj,
    const scalar rhoi,
    const scalar rhoj
)
{
    return continuity ? (pi + pj)/(rhoi*rhoj) : pi/sqr(rhoi) + pj/sqr(rhoj);
}

} // End namespace Foam

#endif
