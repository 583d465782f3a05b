#pragma once
// A minimal fork-join loop over index ranges on all hardware threads (the core's only threading primitive).
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <thread>
#include <vector>

namespace fp {

namespace detail {
inline std::atomic<int>& threadLimitSetting()
{
    static std::atomic<int> limit{0};  // 0: not set, use $FETALPRINT_THREADS or the hardware
    return limit;
}

// How many threads parallelFor() and parallelForPieces() use for count items of at least min_per_thread each.
inline int64_t threadsFor(int64_t count, int64_t min_per_thread, int64_t limit)
{
    return std::clamp<int64_t>(count / std::max<int64_t>(1, min_per_thread), 1, limit);
}

// Runs work(t) for each t in [1, threads) on a thread of its own and work(0) on the calling thread, then waits.
template <typename Work>
void onThreads(int64_t threads, const Work& work)
{
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(threads - 1));
    for (int64_t t = 1; t < threads; ++t) pool.emplace_back([&work, t] { work(t); });
    work(int64_t{0});
    for (auto& thread : pool) thread.join();
}
}  // namespace detail

/// Caps the threads parallelFor() uses (front ends' --threads, determinism tests); 0 restores the default
/// ($FETALPRINT_THREADS when it is a positive number, else every hardware thread). Results never depend on it.
inline void setThreadLimit(int threads) { detail::threadLimitSetting().store(std::max(0, threads)); }

/// The threads parallelFor() may use now (at least 1).
inline int64_t threadLimit()
{
    if (const int set = detail::threadLimitSetting().load(); set > 0) return set;
    static const int64_t from_environment = [] {
        const char* text = std::getenv("FETALPRINT_THREADS");
        const long value = text != nullptr ? std::strtol(text, nullptr, 10) : 0;
        return value > 0 ? static_cast<int64_t>(std::min<long>(value, 1024)) : int64_t{0};
    }();
    if (from_environment > 0) return from_environment;
    return std::max<int64_t>(1, std::thread::hardware_concurrency());
}

/// Calls body(begin, end) on disjoint ranges covering [0, count), one range per thread (threadLimit()), and waits.
/// Runs inline when count < min_per_thread * 2. body must not throw.
template <typename Body>
void parallelFor(int64_t count, Body&& body, int64_t min_per_thread = 4096)
{
    const int64_t threads = detail::threadsFor(count, min_per_thread, threadLimit());
    if (threads <= 1) {
        body(int64_t{0}, count);
        return;
    }
    const int64_t chunk = (count + threads - 1) / threads;
    detail::onThreads(threads, [&](int64_t t) {
        const int64_t begin = std::min(count, t * chunk);
        body(begin, std::min(count, begin + chunk));
    });
}

/// parallelFor() for a body whose work is proportional to its range, cut into pieces that the threads take first
/// come, first served, so that a thread on a slower or busier core takes fewer (a static split waits for the
/// slowest: on the 2-core VM one core often ran a third slower than the other). The pieces, of at least
/// min_per_piece and at most kPiecesPerThread per thread, depend only on count, min_per_piece and threadLimit(); the
/// calling thread runs the first. A body whose result depends only on its range and whose merges do not depend on
/// their order gives the same result whichever thread runs which piece.
constexpr int64_t kPiecesPerThread = 4;

template <typename Body>
void parallelForPieces(int64_t count, Body&& body, int64_t min_per_piece = 4096)
{
    const int64_t most = count / std::max<int64_t>(1, min_per_piece);
    const int64_t threads = detail::threadsFor(count, min_per_piece, threadLimit());
    if (threads <= 1) {
        body(int64_t{0}, count);
        return;
    }
    const int64_t pieces = std::min(most, threads * kPiecesPerThread);
    const int64_t piece = (count + pieces - 1) / pieces;
    std::atomic<int64_t> next{1};  // piece 0 is the calling thread's
    const auto run = [&](int64_t p) {
        for (; p * piece < count; p = next.fetch_add(1, std::memory_order_relaxed))
            body(p * piece, std::min(count, (p + 1) * piece));
    };
    detail::onThreads(threads, [&](int64_t t) { run(t == 0 ? 0 : next.fetch_add(1, std::memory_order_relaxed)); });
}

}  // namespace fp
