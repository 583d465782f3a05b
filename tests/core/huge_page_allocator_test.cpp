#include "core/huge_page_allocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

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

}  // namespace
