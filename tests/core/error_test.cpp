#include "core/error.h"

#include <gtest/gtest.h>

#include "core/progress.h"

namespace {

TEST(Error, MessageNamesFileFieldAndReason)
{
    const fp::InputError error("scan.mha", "DimSize", "expected 3 positive integers, got \"12 x\"");
    EXPECT_STREQ(error.what(), "scan.mha: DimSize: expected 3 positive integers, got \"12 x\"");
    EXPECT_EQ(error.file(), "scan.mha");
    EXPECT_EQ(error.field(), "DimSize");
}

TEST(Error, EmptyPartsAreLeftOut)
{
    EXPECT_STREQ(fp::OutputError("", "", "disk full").what(), "disk full");
    EXPECT_STREQ(fp::OutputError("out.stl", "", "disk full").what(), "out.stl: disk full");
}

TEST(Progress, ReportThrowsOnceCancelled)
{
    std::atomic<bool> cancel{false};
    int calls = 0;
    fp::Progress progress{[&](std::string_view, double) { ++calls; }, &cancel};
    progress.report("stage", 0.5);
    EXPECT_EQ(calls, 1);
    cancel = true;
    EXPECT_THROW(progress.report("stage", 0.6), fp::CancelledError);
    EXPECT_EQ(calls, 1);
}

}  // namespace
