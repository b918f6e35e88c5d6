// uninitialized_allocator.h — std::vector storage that is not zeroed when it is sized.
#pragma once

#include <memory>
#include <new>
#include <utility>

namespace inkbake {

// An allocator whose elements start uninitialised (default-, not value-initialised), for big
// arrays that are filled at once in parallel: zeroing them first would touch every page on one
// core, and first touches are most of the cost of fresh memory.
template <class T>
struct UninitializedAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = UninitializedAllocator<U>;
    };
    UninitializedAllocator() = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
    template <class U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

}  // namespace inkbake
