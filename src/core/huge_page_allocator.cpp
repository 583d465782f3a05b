#include "core/huge_page_allocator.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

namespace fp {
namespace {

constexpr size_t kHugePage = size_t{2} << 20;

// A block's bytes rounded up to whole small pages (4 KiB here; the system's size where larger).
size_t mappedLength(size_t bytes)
{
    static const size_t page = std::max<size_t>(4096, static_cast<size_t>(::sysconf(_SC_PAGESIZE)));
    return (bytes + page - 1) / page * page;
}

struct KeptBlock {
    uintptr_t address;
    size_t length;  // mapped bytes
};

struct Reuse {
    std::mutex mutex;
    int scopes = 0;
    std::vector<KeptBlock> kept;
};

Reuse& reuse()
{
    static Reuse instance;
    return instance;
}

void unmapAll(const std::vector<KeptBlock>& blocks)
{
    for (const KeptBlock& block : blocks) ::munmap(reinterpret_cast<void*>(block.address), block.length);
}

// A fresh mapping of `length` bytes from a 2 MiB boundary (nothing advised or resident yet).
uintptr_t mapAligned(size_t length)
{
    void* mapped = ::mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) throw std::bad_alloc();
    const auto address = reinterpret_cast<uintptr_t>(mapped);
    const uintptr_t aligned = (address + kHugePage - 1) & ~(uintptr_t{kHugePage} - 1);
    if (aligned > address) ::munmap(mapped, aligned - address);
    const uintptr_t tail = aligned + length;
    if (address + length + kHugePage > tail) ::munmap(reinterpret_cast<void*>(tail), address + length + kHugePage - tail);
    return aligned;
}

// A block of `length` bytes at `aligned` advised for huge pages (its fresh pages: the advice is harmless on pages
// moved in, which are huge already), and the part past its last whole 2 MiB made resident at once.
void finishFresh(uintptr_t aligned, size_t length)
{
    ::madvise(reinterpret_cast<void*>(aligned), length, MADV_HUGEPAGE);  // advice
    const size_t whole = length & ~(kHugePage - 1);
    if (whole < length) ::madvise(reinterpret_cast<void*>(aligned + whole), length - whole, MADV_POPULATE_WRITE);
}

// Fresh memory, `length` bytes from a 2 MiB boundary, advised for huge pages; the part past the last whole
// 2 MiB made resident at once.
void* mapFresh(size_t length)
{
    const uintptr_t aligned = mapAligned(length);
    finishFresh(aligned, length);
    return reinterpret_cast<void*>(aligned);
}

// A block of `length` bytes for a request that no kept block holds: the kept blocks' whole huge pages, largest block
// first, are moved (mremap: their page tables, no copy and no clearing) into a fresh 2 MiB-aligned range, spread evenly
// over its huge pages, whose others stay fresh. Spread, not packed at the front: a loop that splits the array into
// equal index ranges, one per thread, gives each thread its share of the fresh pages to clear, where the thread with
// the back half cleared them all while the other waited (smoothing's neighbour lists on the 300³ phantom: that thread
// finished 2–8 ms after the other, 0.5–2 ms with the pages spread). What is left of the kept blocks is returned to go
// back to the system, so the process never holds more than it would without reuse. When a huge page cannot be moved (it
// spans mappings the kernel keeps apart), the moves stop there: it and the rest go back, and the slots not filled stay
// fresh.
void* gatherKept(size_t length, std::vector<KeptBlock>& kept, std::vector<KeptBlock>& release)
{
    const uintptr_t aligned = mapAligned(length);
    std::sort(kept.begin(), kept.end(), [](const KeptBlock& a, const KeptBlock& b) {
        return a.length != b.length ? a.length > b.length : a.address < b.address;
    });
    const size_t slots = length / kHugePage;  // the range's whole huge pages
    size_t available = 0;
    for (const KeptBlock& block : kept) available += block.length / kHugePage;
    const size_t moves = std::min(available, slots);
    // Move j goes to slot ⌊(2j + 1) · slots / (2 · moves)⌋: distinct slots, evenly apart.
    size_t move = 0;
    for (KeptBlock& block : kept) {
        bool failed = false;
        while (move < moves && block.length >= kHugePage) {
            void* to = reinterpret_cast<void*>(aligned + (2 * move + 1) * slots / (2 * moves) * kHugePage);
            if (::mremap(reinterpret_cast<void*>(block.address), kHugePage, kHugePage, MREMAP_MAYMOVE | MREMAP_FIXED, to) ==
                MAP_FAILED) {
                // A failed move may have unmapped its destination already (the kernel does that first): mapped again.
                if (::mmap(to, kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) == MAP_FAILED) {
                    ::munmap(reinterpret_cast<void*>(aligned), length);
                    throw std::bad_alloc();
                }
                failed = true;
                break;
            }
            ++move;
            block.address += kHugePage;
            block.length -= kHugePage;
        }
        if (failed) break;  // the other slots stay fresh
    }
    for (const KeptBlock& block : kept)
        if (block.length > 0) release.push_back(block);
    kept.clear();
    finishFresh(aligned, length);
    return reinterpret_cast<void*>(aligned);
}

}  // namespace

namespace detail {

void* mapLargeBlock(size_t bytes)
{
    const size_t length = mappedLength(bytes);
    Reuse& state = reuse();
    std::vector<KeptBlock> release;
    void* gathered = nullptr;
    {
        std::lock_guard lock(state.mutex);
        if (!state.kept.empty()) {
            auto best = state.kept.end();
            for (auto it = state.kept.begin(); it != state.kept.end(); ++it)
                if (it->length >= length && (best == state.kept.end() || it->length < best->length)) best = it;
            if (best != state.kept.end()) {
                const KeptBlock block = *best;
                state.kept.erase(best);
                // The rest from the next 2 MiB boundary on stays kept if it could hold a block (2 MiB or more);
                // everything else past the request goes back.
                const uintptr_t end = block.address + length;
                const uintptr_t block_end = block.address + block.length;
                uintptr_t kept_from = (end + kHugePage - 1) & ~(uintptr_t{kHugePage} - 1);
                if (kept_from + kHugePage <= block_end) {
                    state.kept.push_back({kept_from, block_end - kept_from});  // in the erased one's room: no throw
                } else {
                    kept_from = block_end;
                }
                if (kept_from > end) ::munmap(reinterpret_cast<void*>(end), kept_from - end);
                return reinterpret_cast<void*>(block.address);
            }
            try {
                release.reserve(state.kept.size());
            } catch (const std::bad_alloc&) {  // no room to list them: all go back, the request is fresh
                release = std::exchange(state.kept, {});
            }
            if (!state.kept.empty()) gathered = gatherKept(length, state.kept, release);
        }
    }
    unmapAll(release);
    return gathered != nullptr ? gathered : mapFresh(length);
}

void unmapLargeBlock(void* block, size_t bytes) noexcept
{
    const size_t length = mappedLength(bytes);
    Reuse& state = reuse();
    {
        std::lock_guard lock(state.mutex);
        if (state.scopes > 0) {
            try {
                state.kept.push_back({reinterpret_cast<uintptr_t>(block), length});
                return;
            } catch (const std::bad_alloc&) {  // no room to note it: given back instead
            }
        }
    }
    ::munmap(block, length);
}

}  // namespace detail

LargeBlockReuse::LargeBlockReuse()
{
    Reuse& state = reuse();
    std::lock_guard lock(state.mutex);
    ++state.scopes;
}

LargeBlockReuse::~LargeBlockReuse()
{
    Reuse& state = reuse();
    std::vector<KeptBlock> release;
    {
        std::lock_guard lock(state.mutex);
        if (--state.scopes == 0) release = std::exchange(state.kept, {});
    }
    unmapAll(release);
}

void LargeBlockReuse::giveBackKept()
{
    Reuse& state = reuse();
    std::vector<KeptBlock> release;
    {
        std::lock_guard lock(state.mutex);
        release = std::exchange(state.kept, {});
    }
    unmapAll(release);
}

size_t LargeBlockReuse::keptBytes()
{
    Reuse& state = reuse();
    std::lock_guard lock(state.mutex);
    size_t bytes = 0;
    for (const KeptBlock& block : state.kept) bytes += block.length;
    return bytes;
}

}  // namespace fp
