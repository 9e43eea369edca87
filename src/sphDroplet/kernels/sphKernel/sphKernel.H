/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphKernel

Description
    Abstract base class of the SPH smoothing kernels W(r, h) in 3D.

    Derived kernels give W and dW/dr analytically. The pair loops do not call
    them: the base class tabulates W and (1/r) dW/dr on a uniform grid in r
    and interpolates linearly, which is inline and accurate to 1e-7 of W(0)
    (tested), far below the SPH truncation error. (A grid in r^2 would save
    the square root but is inaccurate near r = 0, where the kernels are not
    smooth functions of r^2.) Pair symmetry, and so conservation, is
    unaffected by the table.

    Dictionary (constant/sphProperties):
    \verbatim
        kernel          cubicBSpline;   // or wendlandC2
        hByDx           1.3;            // smoothing length over spacing
    \endverbatim

SourceFiles
    sphKernel.C
    sphKernelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernel_H
#define sphKernel_H

#include "dictionary.H"
#include "scalarList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "alignedAllocator.H"
#include "scalarPack.H"
#include <cmath>

namespace Foam
{

class sphKernel
{
    // Private data

        //- Smoothing length [m]
        scalar h_;

        //- Number of table intervals
        static const label nTable_ = 16384;

        //- Interval k of the tables of W and F = (1/r) dW/dr, uniform in
        //  r: the values at its start and their increments over it, in
        //  one record so that a look-up touches one cache line
        struct alignas(32) tableEntry
        {
            scalar W, F, dW, dF;
        };

        alignedVector<tableEntry> table_;

        //- rSupport^2, and nTable/rSupport
        scalar rSupport2_;
        scalar tableScale_;

        //- Colour of a half space at depths 0, dz, ... rSupport below its
        //  surface: 1/2 plus the integral of the kernel's 1D marginal
        scalarList halfSpaceColour_;


protected:

    //- Build the tables from the analytic W and dWdr
    void buildTable();

    //- Build halfSpaceColour_ from the analytic W
    void buildHalfSpaceTable();


public:

    //- Runtime type information
    TypeName("sphKernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphKernel,
        dictionary,
        (const scalar h),
        (h)
    );


    // Constructors

        //- Construct from the smoothing length
        explicit sphKernel(const scalar h);


    // Selectors

        //- Select by name for smoothing length h; dict names the entry
        //  for the error message
        static autoPtr<sphKernel> New
        (
            const word& kernelType,
            const scalar h,
            const dictionary& dict
        );

        //- Select from a dictionary with entries kernel and hByDx
        static autoPtr<sphKernel> New(const dictionary& dict, const scalar dx);


    //- Destructor
    virtual ~sphKernel() = default;


    // Member functions

        //- Smoothing length
        scalar h() const
        {
            return h_;
        }

        //- Support radius as a multiple of h
        virtual scalar supportFactor() const = 0;

        //- Support radius
        scalar rSupport() const
        {
            return supportFactor()*h_;
        }

        //- Analytic kernel value
        virtual scalar W(const scalar r) const = 0;

        //- Analytic radial derivative dW/dr
        virtual scalar dWdr(const scalar r) const = 0;

        //- Analytic second radial derivative d2W/dr2 (for the Hessian
        //  grad grad W of a force derived from kernel gradients)
        virtual scalar d2Wdr2(const scalar r) const = 0;

        //- Tabulated W and F = (1/r) dW/dr from r^2 (r^2 < rSupport^2);
        //  grad_i W_ij = F*(x_i - x_j)
        inline void WF(const scalar r2, scalar& W, scalar& F) const
        {
            const scalar s = std::sqrt(r2)*tableScale_;
            label k = label(s);
            if (k >= nTable_)
            {
                W = 0;
                F = 0;
                return;
            }
            const scalar t = s - k;
            const tableEntry& e = table_[k];
            W = e.W + t*e.dW;
            F = e.F + t*e.dF;
        }

        //- The same for a pack of r^2 (the last entry of the table is
        //  zero, so k = nTable gives W = F = 0 as above)
        SPH_INLINE void WF
        (
            const scalarPack r2,
            scalarPack& W,
            scalarPack& F
        ) const
        {
            // Clamped before the truncation (the same k): the clamp of a
            // labelPack would be a branch per lane
            const scalarPack s = sqrtLanes(r2)*tableScale_;
            const scalarPack nT = scalarPack{} + scalar(nTable_);
            const labelPack k =
                __builtin_convertvector(select(s < nT, s, nT), labelPack);
            const scalarPack t = s - __builtin_convertvector(k, scalarPack);
            const scalar* rec[packWidth];
            for (int l = 0; l < packWidth; ++l)
            {
                rec[l] = &table_[k[l]].W;
            }
            scalarPack e[4] = {};
            if (packsInOneRegister)
            {
                transposeRecords4(rec, e);
            }
            else
            {
                loadRecordLanes<4>(rec, e);
            }
            W = e[0] + t*e[2];
            F = e[1] + t*e[3];
        }

        //- The same for a pack of neighbours, W = F = 0 in its empty lanes
        SPH_INLINE void WF
        (
            const pairPack& p,
            scalarPack& W,
            scalarPack& F
        ) const
        {
            const scalarPack zero = {};
            WF(p.r2, W, F);
            W = select(p.valid, W, zero);
            F = select(p.valid, F, zero);
        }

        //- Tabulated W only
        inline scalar Wtab(const scalar r2) const
        {
            scalar W, F;
            WF(r2, W, F);
            return W;
        }

        //- Squared support radius
        scalar rSupport2() const
        {
            return rSupport2_;
        }

        //- Depth below the flat surface of a uniformly filled half space
        //  at which the kernel sum of the filled volume (the colour) is C:
        //  0 at C = 1/2, negative outside, capped at the support radius
        scalar halfSpaceDepth(const scalar C) const;
};

} // End namespace Foam

#endif
