#include "core/huge_page_allocator.h"

#include <gtest/gtest.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

namespace {

TEST(HugePageAllocator, LargeBlocksAreAlignedToHugePagesAndHoldTheirValues)
{
    fp::LargeVector<uint32_t> values(3'000'000);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(values.data()) % (size_t{2} << 20), 0u);
    std::iota(values.begin(), values.end(), 0u);
    values.resize(5'000'000, 7u);  // reallocates: the copy keeps the values
    EXPECT_EQ(values[2'999'999], 2'999'999u);
    EXPECT_EQ(values[4'999'999], 7u);
    EXPECT_EQ(std::accumulate(values.begin(), values.begin() + 1000, uint64_t{0}), 499'500u);
}

TEST(HugePageAllocator, SmallBlocksComeFromTheHeapWithTheirAlignment)
{
    typedef float Float4 __attribute__((vector_size(16)));
    fp::LargeVector<Float4> small(100);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(small.data()) % 16, 0u);
    small[99] = Float4{1, 2, 3, 4};
    EXPECT_EQ(small[99][2], 3.0f);
}

// A block a little over 2 MiB holds only its own pages: the part past its whole huge page is not mapped (nor made
// resident) up to the next 2 MiB, which rounding the mapping up to huge pages did (4 MiB for this one's 2.1).
TEST(HugePageAllocator, ABlockHoldsNoMemoryPastItsEnd)
{
    constexpr size_t kBytes = (size_t{2} << 20) + 100 * 1024;
    fp::HugePageAllocator<uint8_t> allocator;
    uint8_t* block = allocator.allocate(kBytes);
    std::memset(block, 1, kBytes);
    const size_t end = (kBytes + 4095) / 4096 * 4096;  // the block's last small page ends here
    unsigned char resident = 0;
    ASSERT_EQ(mincore(block + end - 4096, 4096, &resident), 0) << std::strerror(errno);
    EXPECT_EQ(resident & 1, 1);
    for (size_t offset = end; offset < (size_t{4} << 20); offset += 4096) {
        const int rc = mincore(block + offset, 4096, &resident);
        if (rc != 0) {
            EXPECT_EQ(errno, ENOMEM) << "mincore at " << offset << ": " << std::strerror(errno);
        } else {
            EXPECT_EQ(resident & 1, 0) << "the page " << offset << " bytes into a " << kBytes << "-byte block is resident";
        }
        if (rc != 0 || (resident & 1) != 0) break;
    }
    EXPECT_EQ(block[kBytes - 1], 1);
    allocator.deallocate(block, kBytes);
}

// resize(n) leaves the elements unset, so the pages of a fresh block are first touched by whoever fills them (the
// stages fill theirs on all cores), not by a zeroing pass in resize(). A size of whole huge pages: no tail that
// the allocator makes resident itself.
TEST(HugePageAllocator, ResizeLeavesTheElementsOfAFreshBlockUntouched)
{
    constexpr size_t kBytes = size_t{8} << 20;
    fp::LargeVector<uint8_t> values;
    values.resize(kBytes);
    std::vector<unsigned char> resident(kBytes / 4096);
    ASSERT_EQ(mincore(values.data(), kBytes, resident.data()), 0) << std::strerror(errno);
    size_t touched = 0;
    for (const unsigned char page : resident) touched += page & 1;
    EXPECT_EQ(touched, 0u) << "of " << resident.size() << " pages, resize() made " << touched << " resident";
    const fp::LargeVector<uint32_t> zeros(kBytes / 4, 0u);  // a value where zeros are meant
    EXPECT_EQ(std::count(zeros.begin(), zeros.end(), 0u), static_cast<std::ptrdiff_t>(kBytes / 4));
}

constexpr size_t kMiB = size_t{1} << 20;

TEST(LargeBlockReuse, OutsideAScopeFreedBlocksGoBack)
{
    ASSERT_EQ(fp::LargeBlockReuse::keptBytes(), 0u);
    { fp::LargeVector<uint8_t> block(8 * kMiB); }
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 0u);
}

TEST(LargeBlockReuse, AFreedBlockServesTheNextRequestThatFits)
{
    const fp::LargeBlockReuse reuse;
    const void* first = nullptr;
    {
        fp::LargeVector<uint8_t> block(8 * kMiB);
        first = block.data();
    }
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 8 * kMiB);
    // A smaller request takes it; the part from the next 2 MiB past the request on stays kept.
    fp::LargeVector<uint8_t> smaller(3 * kMiB);
    EXPECT_EQ(static_cast<const void*>(smaller.data()), first);
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 4 * kMiB);
    std::fill(smaller.begin(), smaller.end(), uint8_t{5});  // writable to its end
    EXPECT_EQ(smaller.back(), 5);
    fp::LargeVector<uint8_t> rest(4 * kMiB);
    EXPECT_EQ(static_cast<const void*>(rest.data()), static_cast<const uint8_t*>(first) + 4 * kMiB);
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 0u);
}

// A request that no kept block holds is made of their whole huge pages, moved (page tables only: their contents
// come along, nothing is cleared), the largest block first, spread evenly over its huge pages, and fresh memory for
// the rest; what is left of them goes back, so the process never holds more than without reuse.
TEST(LargeBlockReuse, ARequestNoKeptBlockHoldsTakesTheirHugePagesAndGivesTheRestBack)
{
    const fp::LargeBlockReuse reuse;
    { fp::LargeVector<uint8_t> a(4 * kMiB, uint8_t{1}), b(6 * kMiB, uint8_t{2}); }
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 10 * kMiB);
    {
        fp::LargeVector<uint8_t> larger(7 * kMiB);  // resize leaves the bytes as the pages hold them
        EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 0u) << "a's pages went back";
        EXPECT_EQ(reinterpret_cast<uintptr_t>(larger.data()) % (2 * kMiB), 0u);
        EXPECT_EQ(larger[0], 2);                // b's pages, moved: all three huge pages of the request
        EXPECT_EQ(larger[6 * kMiB - 1], 2);
        EXPECT_EQ(larger[6 * kMiB], 0);         // past the last whole huge page: fresh
        EXPECT_EQ(larger[7 * kMiB - 1], 0);
        std::fill(larger.begin(), larger.end(), uint8_t{3});  // writable to its end
        const fp::LargeVector<uint8_t> c(2 * kMiB, uint8_t{4});  // nothing is kept: fresh
    }
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 9 * kMiB);
    // Five huge pages, four kept (the 7's three, then c's): moved to pages 0, 1, 3 and 4 (move j to ⌊(2j + 1)·5/8⌋),
    // so that the fresh one is not all in the back half, which one thread of a loop split in two would clear alone.
    const fp::LargeVector<uint8_t> both(11 * kMiB);
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 0u);
    EXPECT_EQ(both[0], 3);
    EXPECT_EQ(both[4 * kMiB - 1], 3);
    EXPECT_EQ(both[4 * kMiB], 0);  // fresh
    EXPECT_EQ(both[6 * kMiB - 1], 0);
    EXPECT_EQ(both[6 * kMiB], 3);
    EXPECT_EQ(both[8 * kMiB - 1], 3);
    EXPECT_EQ(both[8 * kMiB], 4);
    EXPECT_EQ(both[10 * kMiB - 1], 4);
    EXPECT_EQ(both[10 * kMiB], 0);  // past the last whole huge page: fresh
    EXPECT_EQ(both[11 * kMiB - 1], 0);
}

TEST(LargeBlockReuse, TheLastScopeToEndAndGiveBackKeptGiveTheBlocksBack)
{
    {
        const fp::LargeBlockReuse outer;
        {
            const fp::LargeBlockReuse inner;
            { fp::LargeVector<uint8_t> block(4 * kMiB); }
        }
        EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 4 * kMiB) << "the outer scope still keeps it";
        fp::LargeBlockReuse::giveBackKept();
        EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 0u);
        { fp::LargeVector<uint8_t> block(4 * kMiB); }
        EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 4 * kMiB);
    }
    EXPECT_EQ(fp::LargeBlockReuse::keptBytes(), 0u);
}

// Which of the `pages` 4 KiB pages from `base` are resident (mincore).
std::vector<bool> residentPages(const void* base, size_t pages)
{
    std::vector<unsigned char> bits(pages);
    EXPECT_EQ(mincore(const_cast<void*>(base), pages * 4096, bits.data()), 0) << std::strerror(errno);
    std::vector<bool> out(pages);
    for (size_t k = 0; k < pages; ++k) out[k] = (bits[k] & 1) != 0;
    return out;
}

// Fresh memory on small pages (no huge-page advice): a page is resident only once touched or populated.
struct FreshPages {
    static constexpr size_t kPages = 64;
    uint8_t* base = static_cast<uint8_t*>(
        mmap(nullptr, kPages * 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    FreshPages() { EXPECT_NE(base, MAP_FAILED); }
    ~FreshPages() { munmap(base, kPages * 4096); }
    bool populateWorks() const
    {
        FreshPages probe_memory;  // the kernel has MADV_POPULATE_WRITE (Linux 5.14 on)
        return madvise(probe_memory.base, 4096, MADV_POPULATE_WRITE) == 0;
    }
};

TEST(MakeResident, PopulatesEveryPageUnderTheRangeAndKeepsWhatIsThere)
{
    FreshPages memory;
    if (!memory.populateWorks()) GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14 on)";
    memory.base[5 * 4096 + 7] = 42;  // page 5 resident, with a value
    fp::makeResident(memory.base + 2 * 4096 + 100, 6 * 4096);  // from inside page 2 to inside page 8
    const std::vector<bool> resident = residentPages(memory.base, FreshPages::kPages);
    for (size_t k = 0; k < FreshPages::kPages; ++k)
        EXPECT_EQ(resident[k], k >= 2 && k <= 8) << "page " << k;
    EXPECT_EQ(memory.base[5 * 4096 + 7], 42);
    EXPECT_EQ(memory.base[2 * 4096], 0);
}

TEST(MakeResident, AssignResidentFillsAsAssignDoes)
{
    std::vector<uint32_t> values{1, 2, 3};
    fp::assignResident(values, 100'000, 7u);
    EXPECT_EQ(values.size(), 100'000u);
    EXPECT_EQ(std::count(values.begin(), values.end(), 7u), 100'000);
    std::string text;
    fp::assignResident(text, 5, 'x');
    EXPECT_EQ(text, "xxxxx");
    const fp::LargeVector<uint16_t> zeros = fp::residentVector<uint16_t>(3'000'000, 0);
    EXPECT_EQ(std::count(zeros.begin(), zeros.end(), uint16_t{0}), 3'000'000);
}

// resizeForWriting(): an array on small pages (under 2 MiB) is resident in whole once sized, its elements unset; one
// on huge pages is left to the first touch of whoever fills it, as resize() leaves it.
TEST(MakeResident, ResizeForWritingMakesSmallPagesResidentAndLeavesHugePagesToTheFirstTouch)
{
    FreshPages probe;
    if (!probe.populateWorks()) GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14 on)";
    const auto residentShare = [](const void* data, size_t bytes) {
        const auto begin = reinterpret_cast<uintptr_t>(data) / 4096 * 4096;
        const size_t pages = (reinterpret_cast<uintptr_t>(data) + bytes - begin) / 4096;
        const std::vector<bool> resident = residentPages(reinterpret_cast<const void*>(begin), pages);
        return double(std::count(resident.begin(), resident.end(), true)) / double(pages);
    };
    fp::LargeVector<uint32_t> small;
    fp::resizeForWriting(small, 400'000);  // 1.6 MB: operator new's
    ASSERT_EQ(small.size(), 400'000u);
    EXPECT_EQ(residentShare(small.data() + 1024, (400'000 - 2048) * 4), 1.0);
    fp::LargeVector<uint32_t> large;
    fp::resizeForWriting(large, 2'097'152);  // 8 MiB: whole huge pages, fresh
    ASSERT_EQ(large.size(), 2'097'152u);
    EXPECT_EQ(residentShare(large.data(), 8 * kMiB), 0.0);
    std::fill(small.begin(), small.end(), 3u);
    std::fill(large.begin(), large.end(), 4u);
    EXPECT_EQ(small.back() + large.back(), 7u);
}

// A stand-in for a reserved array over fresh pages, to see which pages ResidentAhead makes resident.
struct ReservedArray {
    using value_type = uint32_t;
    uint32_t* base;
    size_t count = 0;
    size_t room;
    const uint32_t* data() const { return base; }
    size_t size() const { return count; }
    size_t capacity() const { return room; }
};

TEST(MakeResident, ResidentAheadKeepsThePagesTheNextAppendsReachResident)
{
    FreshPages memory;
    if (!memory.populateWorks()) GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux 5.14 on)";
    constexpr size_t kAheadPages = fp::ResidentAhead::kAhead / 4096;  // 8
    ReservedArray array{reinterpret_cast<uint32_t*>(memory.base), 0, 40 * 1024};  // 40 pages of room
    const auto residentCount = [&] {
        const std::vector<bool> resident = residentPages(memory.base, FreshPages::kPages);
        size_t first_gap = 0;
        while (first_gap < resident.size() && resident[first_gap]) ++first_gap;
        EXPECT_EQ(std::count(resident.begin(), resident.end(), true), static_cast<std::ptrdiff_t>(first_gap))
            << "the resident pages are the first ones";
        return first_gap;
    };
    fp::ResidentAhead ahead;
    ahead.before(array, 10);  // 40 bytes needed: those and kAhead more, 9 pages
    EXPECT_EQ(residentCount(), kAheadPages + 1);
    array.count = 1000;  // still within what is resident: nothing more
    ahead.before(array, 10);
    EXPECT_EQ(residentCount(), kAheadPages + 1);
    array.count = 9 * 1024;  // past it: up to kAhead past the next append's end
    ahead.before(array, 1);
    EXPECT_EQ(residentCount(), 9 + kAheadPages + 1);
    array.count = 39 * 1024;  // near the end of the room: never past it
    ahead.before(array, 1000);
    EXPECT_EQ(residentCount(), 40u);
    ReservedArray moved{reinterpret_cast<uint32_t*>(memory.base + 48 * 4096), 0, 4 * 1024};
    ahead.before(moved, 1);  // another array: from its start again
    const std::vector<bool> resident = residentPages(memory.base, FreshPages::kPages);
    EXPECT_TRUE(resident[48] && resident[51] && !resident[52] && !resident[47]);
}

}  // namespace
