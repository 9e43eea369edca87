/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::sphPairTerm

Description
    A model's term of the fused rate loop (Foam::fusedRateLoop). The loop
    evaluates the kernel once per pair and hands every term of the stage
    the kernel value W, its gradient factor F (grad_i W_ij = F x_ij) and
    x_ij; a term provides

        accumulator begin(i)                      its sums for particle i
        void add(acc, j, W, F, x_ij)              one neighbour j
        void end(i, acc, rho_i, dUdt_i)           what it adds to dUdt_i

    and derives from sphPairTermOf<itself>. The loop hands the neighbours
    over in packs of 8 (scalarPack.H); sphPairTermOf's addPack calls add
    for each neighbour of a pack in turn, and a term may provide its own
    addPack(acc, pack, W, F) that sums the lanes at once. The loop is a
    template compiled for each term type in the term's own translation
    unit (double dispatch through runIn), so a new term is one folder with
    its model, registered by name, and the loop and sphSystem are not
    edited. The particle shifting's term (Foam::shiftingTerm) runs beside
    any model's in the same loop (pairTermPair).

SourceFiles
    fusedRateLoopI.H

\*---------------------------------------------------------------------------*/

#ifndef sphPairTerm_H
#define sphPairTerm_H

#include "fusedRateLoop.H"
#include "shiftingTerm.H"

namespace Foam
{

//- The term alone, as a gather of its own over the neighbours (a model's
//  addAcceleration): the sums of the loop, adding to dUdt
template<class Term>
void gatherTerm
(
    const Term& term,
    const vectorField& x,
    const cellLinkedList& neighbours,
    const sphKernel& kernel,
    const scalarField& rho,
    vectorField& dUdt
)
{
    struct gather
    {
        const Term& term;
        const sphKernel& kernel;
        const scalarField& rho;
        vectorField& dUdt;

        struct accumulator
        {
            const Term& term;
            const sphKernel& kernel;
            typename Term::accumulator a;

            SPH_INLINE void addPack(const pairPack& p)
            {
                scalarPack W, F;
                kernel.WF(p, W, F);
                term.addPack(a, p, W, F);
            }
        };

        accumulator begin(const label i) const
        {
            return accumulator{term, kernel, term.begin(i)};
        }

        void end(const label i, const accumulator& acc) const
        {
            term.end(i, acc.a, rho[i], dUdt[i]);
        }
    };

    neighbours.gatherPacks
    (
        x, kernel.rSupport2(), gather{term, kernel, rho, dUdt}
    );
}

class sphPairTerm
{
public:

    virtual ~sphPairTerm() = default;

    //- Run the loop with this term; the pairs the loop visited
    virtual label runIn(const fusedRateLoop& loop) const = 0;

    //- Run the loop with this term and the shifting's
    virtual label runIn
    (
        const fusedRateLoop& loop,
        const shiftingTerm& shift
    ) const = 0;

    //- The term alone, as a gather of its own (gatherTerm), adding to dUdt
    virtual void gatherIn
    (
        const vectorField& x,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        const scalarField& rho,
        vectorField& dUdt
    ) const = 0;
};


//- Two terms summed in one loop: each pair is handed to both, and the end
//  of particle i to A, then B
template<class A, class B>
struct pairTermPair
{
    const A& a;
    const B& b;

    struct accumulator
    {
        typename A::accumulator a;
        typename B::accumulator b;
    };

    accumulator begin(const label i) const
    {
        return accumulator{a.begin(i), b.begin(i)};
    }

    SPH_INLINE void addPack
    (
        accumulator& acc,
        const pairPack& p,
        const scalarPack W,
        const scalarPack F
    ) const
    {
        a.addPack(acc.a, p, W, F);
        b.addPack(acc.b, p, W, F);
    }

    void end
    (
        const label i,
        const accumulator& acc,
        const scalar rho,
        vector& dUdt
    ) const
    {
        a.end(i, acc.a, rho, dUdt);
        b.end(i, acc.b, rho, dUdt);
    }
};


//- The base of a term of type Derived: runIn compiles the loop for it
template<class Derived>
class sphPairTermOf
:
    public sphPairTerm
{
public:

    virtual label runIn(const fusedRateLoop& loop) const
    {
        return loop.run(static_cast<const Derived&>(*this));
    }

    virtual label runIn
    (
        const fusedRateLoop& loop,
        const shiftingTerm& shift
    ) const
    {
        return loop.run
        (
            pairTermPair<Derived, shiftingTerm>
            {
                static_cast<const Derived&>(*this), shift
            }
        );
    }

    virtual void gatherIn
    (
        const vectorField& x,
        const cellLinkedList& neighbours,
        const sphKernel& kernel,
        const scalarField& rho,
        vectorField& dUdt
    ) const
    {
        gatherTerm
        (
            static_cast<const Derived&>(*this), x, neighbours, kernel, rho,
            dUdt
        );
    }

    //- The neighbours of a pack one by one, in their order
    template<class Accumulator>
    SPH_INLINE void addPack
    (
        Accumulator& a,
        const pairPack& p,
        const scalarPack W,
        const scalarPack F
    ) const
    {
        for (label l = 0; l < p.n; ++l)
        {
            static_cast<const Derived&>(*this).add
            (
                a, p.j[l], W[l], F[l], vector(p.rx[l], p.ry[l], p.rz[l])
            );
        }
    }
};


//- The term that adds nothing
struct noPairTerm
{
    struct accumulator {};

    accumulator begin(const label) const
    {
        return accumulator();
    }

    inline void add
    (
        accumulator&,
        const label,
        const scalar,
        const scalar,
        const vector&
    ) const
    {}

    SPH_INLINE void addPack
    (
        accumulator&,
        const pairPack&,
        const scalarPack,
        const scalarPack
    ) const
    {}

    void end(const label, const accumulator&, const scalar, vector&) const
    {}
};

} // End namespace Foam

#include "fusedRateLoopI.H"

#endif
