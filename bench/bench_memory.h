#pragma once
// Peak memory in the benchmarks: what a body adds to the process at its peak, from the kernel's counters.
#include <malloc.h>

#include <fstream>
#include <string>

namespace fp::bench {

/// This process's resident-set counter in MB: "VmRSS" (now) or "VmHWM" (peak since the last reset).
inline double statusMegabytes(const std::string& field)
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1)) / 1024.0;
    return 0.0;
}

/// Peak memory that body adds on top of what the process holds now: free heap memory goes back to the system
/// first, then the kernel's high-water mark is reset.
template <typename Body>
double peakExtraMegabytes(Body&& body)
{
    ::malloc_trim(0);
    std::ofstream("/proc/self/clear_refs") << "5";
    const double before = statusMegabytes("VmRSS");
    body();
    return statusMegabytes("VmHWM") - before;
}

}  // namespace fp::bench
