/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::densityReinitialisation

Description
    Abstract base class of the periodic density re-initialisation (the
    paper's eqs. 13-14), which restores the consistency between mass,
    density and occupied volume that the continuity equation loses.

    \verbatim
        densityReinitialisation
        {
            model       MLS;    // none, summation, shepard or MLS
            interval    20;     // every N steps
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisation_H
#define densityReinitialisation_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "sphParticles.H"
#include "cellLinkedList.H"
#include "sphKernel.H"

namespace Foam
{

class densityReinitialisation
{
    //- Re-initialise every interval_ steps (0: never)
    label interval_;

public:

    TypeName("densityReinitialisation");

    declareRunTimeSelectionTable
    (
        autoPtr,
        densityReinitialisation,
        dictionary,
        (const dictionary& dict),
        (dict)
    );


    // Constructors

        explicit densityReinitialisation(const dictionary& dict);


    // Selectors

        static autoPtr<densityReinitialisation> New(const dictionary& dict);


    virtual ~densityReinitialisation() = default;


    // Member functions

        label interval() const
        {
            return interval_;
        }

        //- Is a re-initialisation due after step stepIndex?
        bool due(const label stepIndex) const
        {
            return interval_ > 0 && stepIndex % interval_ == 0;
        }

        //- Neighbour loops that correct() runs (for pair counts)
        virtual label nLoops() const = 0;

        //- The re-initialised density of every particle, from the cloud
        //  sorted by the neighbour list
        virtual void correct
        (
            const sphParticles& cloud,
            const cellLinkedList& neighbours,
            const sphKernel& kernel,
            scalarField& rhoNew
        ) const = 0;
};

} // End namespace Foam

#endif
