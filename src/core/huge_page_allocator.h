#pragma once
// An allocator for the large per-stage arrays (mesh rings, smoothing buffers, STL groups). On Linux each block of
// 2 MiB or more is mapped 2 MiB-aligned and advised for transparent huge pages, so touching it first costs one
// page fault per 2 MiB instead of one per 4 KiB (measured on this project's VM: 64 MiB in 14–30 ms instead of
// 700 ms under load). The mapping ends where the block does (rounded to a 4 KiB page), so the part past its last
// whole 2 MiB is on small pages: rounding it up to a huge page cost up to 2 MiB each (a 631 k-vertex array of
// uint32 took 4 MiB for its 2.5 MiB; 14 MB of decimation's peak on the 300³ phantom). That part is made resident
// at once, in one call: faulting its small pages in one by one made a conversion ~30 ms slower here. Smaller
// blocks come from operator new.
//
// resize(n) and the count constructor leave elements of trivially constructible types unset (default-
// initialised, like std::make_unique_for_overwrite), for the arrays a stage then writes in whole, on all cores:
// their first touch is there and not in a serial zeroing pass before it (value-initialising the surface's, the
// sweeps' and decimation's output arrays cost the 300³ phantom's conversion 15–25 ms). Give a value (v.assign(n, 0),
// v(n, 0)) where zeros are meant.
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

namespace fp {

template <typename T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr size_t kHugePage = size_t{2} << 20;

    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept  // NOLINT: allocators convert implicitly
    {
    }

    /// Allocates n objects' storage. Throws std::bad_alloc when the system has no memory for it.
    T* allocate(size_t n)
    {
        if (n > SIZE_MAX / sizeof(T)) throw std::bad_alloc();
        const size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes, std::align_val_t(alignof(T))));
        const size_t length = mappedLength(bytes);
        void* mapped = ::mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (mapped == MAP_FAILED) throw std::bad_alloc();
        // Keep the part from the first 2 MiB boundary on, `length` long.
        const auto address = reinterpret_cast<uintptr_t>(mapped);
        const uintptr_t aligned = (address + kHugePage - 1) & ~(uintptr_t{kHugePage} - 1);
        if (aligned > address) ::munmap(mapped, aligned - address);
        const uintptr_t tail = aligned + length;
        if (address + length + kHugePage > tail) ::munmap(reinterpret_cast<void*>(tail), address + length + kHugePage - tail);
        ::madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);  // advice only: failure is harmless
        const size_t whole = length & ~(kHugePage - 1);
        if (whole < length) ::madvise(reinterpret_cast<void*>(aligned + whole), length - whole, MADV_POPULATE_WRITE);
        return reinterpret_cast<T*>(aligned);
    }

    void deallocate(T* pointer, size_t n) noexcept
    {
        const size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) ::operator delete(pointer, std::align_val_t(alignof(T)));
        else ::munmap(pointer, mappedLength(bytes));
    }

    /// Default-initialises: see above.
    template <typename U>
    void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U))
    {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept
    {
        return true;
    }

private:
    // The block's bytes rounded up to whole small pages (4 KiB here; the system's size where larger).
    static size_t mappedLength(size_t bytes)
    {
        static const size_t page = std::max<size_t>(4096, static_cast<size_t>(::sysconf(_SC_PAGESIZE)));
        return (bytes + page - 1) / page * page;
    }
};

/// A std::vector whose large storage lives on transparent huge pages; resize(n) leaves trivial elements unset.
template <typename T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace fp
