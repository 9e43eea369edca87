/*---------------------------------------------------------------------------*\
    sphDropletFoam: SPH collisions of liquid drops

Class
    Foam::alignedAllocator

Description
    A std::vector allocator that honours alignof(T): C++11's operator new
    aligns to 16 bytes only, so a vector of cache-line records (alignas(64))
    would otherwise straddle two lines per record.

\*---------------------------------------------------------------------------*/

#ifndef alignedAllocator_H
#define alignedAllocator_H

#include <cstdlib>
#include <cstddef>
#include <new>
#include <vector>

namespace Foam
{

template<class T>
struct alignedAllocator
{
    typedef T value_type;

    alignedAllocator() = default;

    template<class U>
    alignedAllocator(const alignedAllocator<U>&)
    {}

    T* allocate(const std::size_t n)
    {
        void* p = nullptr;
        const std::size_t a =
            alignof(T) < sizeof(void*) ? sizeof(void*) : alignof(T);
        if (posix_memalign(&p, a, n*sizeof(T)) != 0)
        {
            throw std::bad_alloc();
        }
        return static_cast<T*>(p);
    }

    void deallocate(T* p, const std::size_t)
    {
        std::free(p);
    }

    template<class U>
    bool operator==(const alignedAllocator<U>&) const
    {
        return true;
    }

    template<class U>
    bool operator!=(const alignedAllocator<U>&) const
    {
        return false;
    }
};

//- A vector whose records are aligned as their type asks
template<class T>
using alignedVector = std::vector<T, alignedAllocator<T>>;

} // End namespace Foam

#endif
