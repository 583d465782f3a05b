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
#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

namespace fp {

namespace detail {
/// A block of at least `bytes` (>= 2 MiB) bytes, 2 MiB-aligned, as described above (or one a LargeBlockReuse kept).
/// Throws std::bad_alloc when the system has no memory for it.
void* mapLargeBlock(size_t bytes);
/// Frees a block from mapLargeBlock(bytes), or keeps it for reuse while a LargeBlockReuse is alive.
void unmapLargeBlock(void* block, size_t bytes) noexcept;
}  // namespace detail

/// While one of these is alive (on any thread), the large blocks freed are kept and handed out again instead of
/// going back to the system, whose fresh pages it must zero and fault in: on the 300³ phantom a conversion maps
/// ~240 MB of them for a peak of 96 MiB, and the kernel's zeroing was 8 % of the process's CPU time. A request
/// takes the smallest kept block that holds it (what it does not need, from the next 2 MiB on, stays kept; the
/// part up to there goes back). When none holds it, every kept block goes back before fresh memory is mapped, so
/// the blocks alone never hold more than without reuse. Memory from operator new (blocks under 2 MiB) can still
/// grow while blocks are kept: a stage about to grow it at its peak calls giveBackKept() first (decimation's
/// walks do). The last one alive gives back what is kept. Nests. The pipeline's entry points hold one.
class LargeBlockReuse {
public:
    LargeBlockReuse();
    ~LargeBlockReuse();
    LargeBlockReuse(const LargeBlockReuse&) = delete;
    LargeBlockReuse& operator=(const LargeBlockReuse&) = delete;

    /// Gives back every kept block now.
    static void giveBackKept();
    /// The bytes kept now (for tests).
    static size_t keptBytes();
};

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
        return static_cast<T*>(detail::mapLargeBlock(bytes));
    }

    void deallocate(T* pointer, size_t n) noexcept
    {
        const size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) ::operator delete(pointer, std::align_val_t(alignof(T)));
        else detail::unmapLargeBlock(pointer, bytes);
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

};

/// A std::vector whose large storage lives on transparent huge pages; resize(n) leaves trivial elements unset.
template <typename T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace fp
