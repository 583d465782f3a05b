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
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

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
/// part up to there goes back). When none holds it, it is made of the kept blocks' whole huge pages, moved to it
/// (mremap: page tables only, no copy, no clearing; 28 MB of the 300³ phantom's 142 MB of fresh huge pages) and
/// spread evenly over it, so that each thread of a loop split by index clears its share of the fresh pages, and
/// fresh memory for the rest; what is left of them goes back, so the blocks alone never hold more than without
/// reuse. Memory from operator new (blocks under 2 MiB) can still grow while blocks are kept: a stage about to
/// grow it at its peak calls giveBackKept() first (decimation's walks do). The last one alive gives back what is
/// kept. Nests. The pipeline's entry points hold one.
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

/// The same elements as a std::vector (found by argument-dependent lookup; either order, C++20).
template <typename T>
bool operator==(const LargeVector<T>& a, const std::vector<T>& b)
{
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

/// Makes the memory under [data, data + bytes) resident now, in one system call (MADV_POPULATE_WRITE, Linux 5.14
/// on; elsewhere it does nothing), for an array about to be written in whole: on this project's VM the first
/// touch of a fresh 4 KiB page costs ~8 µs (the fault is a trip through the hypervisor), populating it ~0.7 µs.
/// The 300³ phantom's conversion took ~6,400 such faults, 1,000 of them in serial zeroing passes. The contents
/// are unchanged (pages already resident stay as they are); the whole pages under the range are populated.
/// Inline (no library code): the DICOM module's readers use it too.
inline void makeResident(void* data, size_t bytes) noexcept
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    if (bytes == 0) return;
    constexpr uintptr_t kPage = 4096;  // a larger system page only makes the range cover more of its pages
    const uintptr_t begin = reinterpret_cast<uintptr_t>(data) & ~(kPage - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes + kPage - 1) & ~(kPage - 1);
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);  // advice: failure is harmless
#else
    (void)data;
    (void)bytes;
#endif
}

/// v.reserve(n) with the storage for n elements made resident (makeResident()), for an array about to be filled
/// in whole (by assign(), or by a LargeVector's resize(), which leaves plain elements unset). Any contiguous
/// container with reserve() (std::vector, LargeVector, std::string).
template <typename Vector>
void reserveResident(Vector& v, size_t n)
{
    v.reserve(n);
    makeResident(v.data(), n * sizeof(typename Vector::value_type));
}

/// v.assign(n, value) with v's storage made resident first (reserveResident()): for an array zeroed or filled at
/// once.
template <typename Vector>
void assignResident(Vector& v, size_t n, const typename Vector::value_type& value)
{
    v.clear();
    reserveResident(v, n);
    v.assign(n, value);
}

/// Keeps the part of a reserved array that its appends are about to reach resident, kAhead bytes past what the
/// next appends need at a time (makeResident()): for an array reserved in whole and filled as a stage goes
/// (decimation's walks' pools and logs: their first touches were ~2,100 of the 300³ phantom's conversion's
/// faults). Starts again from the array's start when its storage moved (a reallocation or another array).
class ResidentAhead {
public:
    static constexpr size_t kAhead = size_t{32} << 10;

    /// Before `more` elements are appended to v (within its capacity: never past it).
    template <typename Vector>
    void before(const Vector& v, size_t more)
    {
        using T = typename Vector::value_type;
        const auto* data = reinterpret_cast<const char*>(v.data());
        if (data != m_data) {
            m_data = data;
            m_resident = 0;
        }
        const size_t needed = (v.size() + more) * sizeof(T);
        if (needed <= m_resident) return;
        const size_t upto = std::min(v.capacity() * sizeof(T), needed + kAhead);
        if (upto > m_resident) makeResident(const_cast<char*>(data) + m_resident, upto - m_resident);
        m_resident = std::max(m_resident, upto);
    }

private:
    const char* m_data = nullptr;
    size_t m_resident = 0;  ///< bytes from m_data on
};

/// v.resize(n), elements unset, for an array about to be written in whole on all cores: storage under 2 MiB (operator
/// new's, on small pages) is made resident first, in one call (makeResident(): ~0.7 µs a page instead of a fault's
/// ~8 µs; a 500 k-vertex array of uint32 is 1.9 MB, ~2 ms of faults per thread); huge pages are left to the threads'
/// first touch, which clears them on all cores.
template <typename T>
void resizeForWriting(LargeVector<T>& v, size_t n)
{
    if (n * sizeof(T) < HugePageAllocator<T>::kHugePage) reserveResident(v, n);
    v.resize(n);
}

/// A LargeVector of n copies of value, its storage made resident first (assignResident()).
template <typename T>
LargeVector<T> residentVector(size_t n, const T& value)
{
    LargeVector<T> v;
    assignResident(v, n, value);
    return v;
}

}  // namespace fp
