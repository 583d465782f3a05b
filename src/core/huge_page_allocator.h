#pragma once
// An allocator for the large per-stage arrays (mesh rings, smoothing buffers, STL groups). On Linux each block of
// 2 MiB or more is mapped 2 MiB-aligned and advised for transparent huge pages, so touching it first costs one
// page fault per 2 MiB instead of one per 4 KiB (measured on this project's VM: 64 MiB in 14–30 ms instead of
// 700 ms under load). Smaller blocks come from operator new.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>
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
        const size_t rounded = roundUp(bytes);
        void* mapped = ::mmap(nullptr, rounded + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (mapped == MAP_FAILED) throw std::bad_alloc();
        // Keep the 2 MiB-aligned part only.
        const auto address = reinterpret_cast<uintptr_t>(mapped);
        const uintptr_t aligned = (address + kHugePage - 1) & ~(uintptr_t{kHugePage} - 1);
        if (aligned > address) ::munmap(mapped, aligned - address);
        const uintptr_t tail = aligned + rounded;
        if (address + rounded + kHugePage > tail) ::munmap(reinterpret_cast<void*>(tail), address + rounded + kHugePage - tail);
        ::madvise(reinterpret_cast<void*>(aligned), rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
        return reinterpret_cast<T*>(aligned);
    }

    void deallocate(T* pointer, size_t n) noexcept
    {
        const size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) ::operator delete(pointer, std::align_val_t(alignof(T)));
        else ::munmap(pointer, roundUp(bytes));
    }

    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept
    {
        return true;
    }

private:
    static size_t roundUp(size_t bytes) { return (bytes + kHugePage - 1) & ~(kHugePage - 1); }
};

/// A std::vector whose large storage lives on transparent huge pages.
template <typename T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace fp
