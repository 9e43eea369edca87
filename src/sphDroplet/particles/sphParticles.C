#include "sphParticles.H"
#include "Pstream.H"

namespace
{

// Apply new[k] = old[newToOld[k]] to one array
template<class ListType>
void reorderList(ListType& list, const Foam::labelList& newToOld)
{
    ListType old(std::move(list));
    list.setSize(newToOld.size());
    const Foam::label n = newToOld.size();
    #pragma omp parallel for schedule(static)
    for (Foam::label k = 0; k < n; ++k)
    {
        list[k] = old[newToOld[k]];
    }
}


// Append other's entries to an optional array of n entries (empty, or n),
// an empty side counting as zeros
template<class ListType>
void appendOptional
(
    ListType& list,
    const Foam::label n,
    const ListType& other,
    const Foam::label nOther
)
{
    if (list.empty() && other.empty())
    {
        return;
    }
    list.setSize(n, Foam::Zero);
    if (other.empty())
    {
        list.setSize(n + nOther, Foam::Zero);
    }
    else
    {
        list.append(other);
    }
}

} // End anonymous namespace


// Every per-particle array, once: keeps resize, reorder and append in step
#define SPH_FOR_ALL_ARRAYS(OP)                                                 \
    OP(x); OP(U); OP(rho); OP(e); OP(mass); OP(dropId); OP(origId);            \
    OP(procId); OP(dUdt); OP(drhodt); OP(dedt); OP(dxXSPH); OP(p); OP(c);      \
    OP(n);

// The arrays that are empty until a model uses them (sphParticles.H)
#define SPH_FOR_OPTIONAL_ARRAYS(OP)                                            \
    OP(colour); OP(gradColour);


Foam::sphParticles Foam::sphParticles::cube
(
    const label nSide,
    const scalar dx,
    const scalar rho0
)
{
    sphParticles cloud;
    cloud.setSize(nSide*nSide*nSide);
    label k = 0;
    for (label i = 0; i < nSide; ++i)
    for (label j = 0; j < nSide; ++j)
    for (label l = 0; l < nSide; ++l)
    {
        cloud.x[k] = dx*vector(i, j, l);
        cloud.rho[k] = rho0;
        cloud.mass[k] = rho0*pow3(dx);
        cloud.dropId[k] = 0;
        cloud.origId[k] = k;
        cloud.procId[k] = Pstream::myProcNo();
        ++k;
    }
    return cloud;
}


void Foam::sphParticles::setSize(const label n)
{
    x.setSize(n, Zero); U.setSize(n, Zero); rho.setSize(n, Zero);
    e.setSize(n, Zero); mass.setSize(n, Zero); dropId.setSize(n, -1);
    origId.setSize(n, -1); procId.setSize(n, Pstream::myProcNo());
    dUdt.setSize(n, Zero); drhodt.setSize(n, Zero);
    dedt.setSize(n, Zero); dxXSPH.setSize(n, Zero); p.setSize(n, Zero);
    c.setSize(n, Zero);
    this->n.setSize(n, Zero);
    colour.clear(); gradColour.clear();
}


void Foam::sphParticles::reorder(const labelList& newToOld)
{
    #define SPH_REORDER(a) reorderList(a, newToOld)
    SPH_FOR_ALL_ARRAYS(SPH_REORDER)
    #undef SPH_REORDER
    #define SPH_REORDER_OPTIONAL(a) if (a.size()) reorderList(a, newToOld)
    SPH_FOR_OPTIONAL_ARRAYS(SPH_REORDER_OPTIONAL)
    #undef SPH_REORDER_OPTIONAL
}


void Foam::sphParticles::keep(const boolList& keepFlags)
{
    labelList newToOld(size());
    label k = 0;
    forAll(keepFlags, i)
    {
        if (keepFlags[i])
        {
            newToOld[k++] = i;
        }
    }
    newToOld.setSize(k);
    reorder(newToOld);
}


void Foam::sphParticles::append(const sphParticles& other)
{
    #define SPH_APPEND_OPTIONAL(a) appendOptional(a, size(), other.a, other.size())
    SPH_FOR_OPTIONAL_ARRAYS(SPH_APPEND_OPTIONAL)
    #undef SPH_APPEND_OPTIONAL
    #define SPH_APPEND(a) a.append(other.a)
    SPH_FOR_ALL_ARRAYS(SPH_APPEND)
    #undef SPH_APPEND
}


Foam::sphParticles Foam::sphParticles::subset(const labelUList& idx) const
{
    sphParticles sub;
    #define SPH_SUBSET(a)                                                      \
        sub.a.setSize(idx.size());                                             \
        forAll(idx, k) { sub.a[k] = a[idx[k]]; }
    SPH_FOR_ALL_ARRAYS(SPH_SUBSET)
    #define SPH_SUBSET_OPTIONAL(a) if (a.size()) { SPH_SUBSET(a); }
    SPH_FOR_OPTIONAL_ARRAYS(SPH_SUBSET_OPTIONAL)
    #undef SPH_SUBSET_OPTIONAL
    #undef SPH_SUBSET
    return sub;
}


void Foam::sphParticles::write(Ostream& os) const
{
    #define SPH_WRITE(a) os << a
    SPH_FOR_ALL_ARRAYS(SPH_WRITE)
    SPH_FOR_OPTIONAL_ARRAYS(SPH_WRITE)
    #undef SPH_WRITE
}


void Foam::sphParticles::read(Istream& is)
{
    #define SPH_READ(a) is >> a
    SPH_FOR_ALL_ARRAYS(SPH_READ)
    SPH_FOR_OPTIONAL_ARRAYS(SPH_READ)
    #undef SPH_READ
}


Foam::scalar Foam::sphParticles::totalMass() const
{
    return sum(mass);
}


Foam::vector Foam::sphParticles::momentum() const
{
    vector mom(Zero);
    forAll(x, i)
    {
        mom += mass[i]*U[i];
    }
    return mom;
}


Foam::scalar Foam::sphParticles::kineticEnergy() const
{
    scalar ke = 0;
    forAll(x, i)
    {
        ke += 0.5*mass[i]*magSqr(U[i]);
    }
    return ke;
}


Foam::scalar Foam::sphParticles::internalEnergy() const
{
    scalar ie = 0;
    forAll(x, i)
    {
        ie += mass[i]*e[i];
    }
    return ie;
}


Foam::scalar Foam::sphParticles::maxSpeed() const
{
    scalar u2 = 0;
    forAll(U, i)
    {
        u2 = max(u2, magSqr(U[i]));
    }
    return sqrt(u2);
}
