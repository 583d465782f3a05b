#pragma once
// A minimal fork-join loop over index ranges on all hardware threads (the core's only threading primitive).
#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

namespace fp {

/// Calls body(begin, end) on disjoint ranges covering [0, count), one range per hardware thread, and waits.
/// Runs inline when count < min_per_thread * 2. body must not throw.
template <typename Body>
void parallelFor(int64_t count, Body&& body, int64_t min_per_thread = 4096)
{
    const int64_t hardware = std::max<int64_t>(1, std::thread::hardware_concurrency());
    const int64_t threads = std::clamp<int64_t>(count / std::max<int64_t>(1, min_per_thread), 1, hardware);
    if (threads <= 1) {
        body(int64_t{0}, count);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(threads - 1));
    const int64_t chunk = (count + threads - 1) / threads;
    for (int64_t t = 1; t < threads; ++t) {
        const int64_t begin = std::min(count, t * chunk);
        const int64_t end = std::min(count, begin + chunk);
        pool.emplace_back([&body, begin, end] { body(begin, end); });
    }
    body(int64_t{0}, std::min(count, chunk));
    for (auto& thread : pool) thread.join();
}

}  // namespace fp
