#pragma once
// Large buffers on transparent huge pages: a first touch of 4 KiB pages costs a page fault each, which on a
// virtual machine can cost 10× the memory bandwidth (27 MB: ~400 ms on 4 KiB pages, ~30 ms on 2 MiB pages,
// measured on the 2-core VM); with THP in "madvise" mode only advised memory gets huge pages.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/huge_page_allocator.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fp {

/// Resizes an empty vector to n value-initialised elements, asking the kernel for huge pages first when the
/// buffer is large (>= 4 MiB) and making it resident in one call (makeResident(): the parts before the first and
/// after the last 2 MiB boundary are on small pages, ~1,000 faults on a 27 MB volume otherwise). Contents and
/// behaviour are those of v.resize(n); the advice only speeds it up. Precondition: v is empty.
template <typename T>
void resizeOnHugePages(std::vector<T>& v, size_t n)
{
    constexpr size_t kHugePage = size_t{2} << 20;
    v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const size_t bytes = n * sizeof(T);
    if (bytes >= 2 * kHugePage) {
        // Advise the 2 MiB-aligned pages inside the allocation; failure only means 4 KiB pages.
        const auto begin = (reinterpret_cast<uintptr_t>(v.data()) + kHugePage - 1) & ~(kHugePage - 1);
        const auto end = (reinterpret_cast<uintptr_t>(v.data()) + bytes) & ~(kHugePage - 1);
        if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
        makeResident(v.data(), bytes);
    }
#endif
    v.resize(n);
}

}  // namespace fp
