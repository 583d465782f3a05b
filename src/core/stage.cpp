#include "core/stage.h"

#include <cstdio>

namespace fp {

std::string stageTable(const StageTimings& timings)
{
    std::string table;
    char line[64];
    for (const Stage stage : kAllStages) {
        if (!ranStage(timings, stage)) continue;
        std::snprintf(line, sizeof line, "  %-11s %7.3f s\n", std::string(stageName(stage)).c_str(),
                      stageSeconds(timings, stage));
        table += line;
    }
    std::snprintf(line, sizeof line, "  %-11s %7.3f s\n", "total", totalSeconds(timings));
    return table + line;
}

}  // namespace fp
