#include "core/stage.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

TEST(Stage, NamesAreUniqueAndRoundTrip)
{
    std::set<std::string_view> names;
    for (const fp::Stage stage : fp::kAllStages) {
        const std::string_view name = fp::stageName(stage);
        EXPECT_FALSE(name.empty());
        EXPECT_EQ(name.find(' '), std::string_view::npos) << name;
        EXPECT_TRUE(names.insert(name).second) << "duplicate stage name " << name;
        EXPECT_EQ(fp::stageFromName(name), stage);
    }
    EXPECT_EQ(names.size(), static_cast<size_t>(fp::kStageCount));
    EXPECT_FALSE(fp::stageFromName("scan conversion").has_value());
    EXPECT_EQ(fp::stageName(fp::Stage::Surface), "surface");
}

TEST(Stage, RunOrderIsTheEnumOrder)
{
    for (int i = 1; i < fp::kStageCount; ++i) EXPECT_LT(fp::kAllStages[i - 1], fp::kAllStages[i]);
    EXPECT_LT(fp::Stage::Threshold, fp::Stage::Surface);
    EXPECT_LT(fp::Stage::Check, fp::Stage::Write);
}

TEST(Stage, TimingsSumRepeatedStagesAndTableFollowsStageOrder)
{
    const fp::StageTimings timings = {{fp::Stage::Write, 0.5}, {fp::Stage::Read, 0.25}, {fp::Stage::Write, 0.25}};
    EXPECT_DOUBLE_EQ(fp::stageSeconds(timings, fp::Stage::Write), 0.75);
    EXPECT_DOUBLE_EQ(fp::stageSeconds(timings, fp::Stage::Surface), 0.0);
    EXPECT_TRUE(fp::ranStage(timings, fp::Stage::Read));
    EXPECT_FALSE(fp::ranStage(timings, fp::Stage::Verify));
    EXPECT_DOUBLE_EQ(fp::totalSeconds(timings), 1.0);
    const std::string table = fp::stageTable(timings);
    const size_t read = table.find("read"), write = table.find("write"), total = table.find("total");
    ASSERT_NE(read, std::string::npos) << table;
    ASSERT_NE(write, std::string::npos) << table;
    ASSERT_NE(total, std::string::npos) << table;
    EXPECT_LT(read, write);
    EXPECT_LT(write, total);
    EXPECT_NE(table.find("0.750 s"), std::string::npos) << table;
    EXPECT_NE(table.find("1.000 s"), std::string::npos) << table;
    EXPECT_EQ(table.find("surface"), std::string::npos) << "stages that did not run are not listed";
}

TEST(Stage, ClockRecordsConsecutiveStages)
{
    fp::StageTimings timings;
    fp::StageClock clock(timings);
    clock.finish(fp::Stage::Threshold);
    clock.finish(fp::Stage::Components);
    ASSERT_EQ(timings.size(), 2u);
    EXPECT_EQ(timings[0].stage, fp::Stage::Threshold);
    EXPECT_EQ(timings[1].stage, fp::Stage::Components);
    EXPECT_GE(timings[0].seconds, 0.0);
    EXPECT_GE(timings[1].seconds, 0.0);
}

}  // namespace
