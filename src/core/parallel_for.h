#pragma once
// A minimal fork-join loop over index ranges on all hardware threads (the core's only threading primitive).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <thread>
#include <vector>

#if defined(__unix__)
#include <pthread.h>
#endif
#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <ctime>
#endif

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

// The threads onThreads() hands its work to. Starting a thread and joining it cost ~50 µs on this project's VM (a
// clone, and page faults on its stack, which glibc gives back at each exit), and a conversion runs ~130 parallel loops,
// each waiting on its thread's start (the 300³ phantom: 0.427 → 0.410 s with this pool). A worker waits on a slot of
// its own, spinning a little first (the next loop mostly comes within microseconds), then asleep on a futex. One caller
// at a time uses the pool; a loop that finds it in use (another thread's loop, or one started from inside a loop)
// starts threads of its own, as all loops did before, and so does every loop in a child of fork(). Never destroyed: a
// worker may still be asleep in it at exit.
class WorkerPool {
public:
    using Task = void (*)(const void* work, int64_t t);

    static WorkerPool& instance()
    {
        static WorkerPool* const pool = [] {
            auto* made = new WorkerPool();
#if defined(__unix__)
            // A child of fork() has none of the workers: its loops start threads of their own.
            ::pthread_atfork(nullptr, nullptr, [] { instance().m_forked.store(true, std::memory_order_relaxed); });
#endif
            return made;
        }();
        return *pool;
    }

    /// Takes the pool for one loop; false when it is in use (then the caller starts threads of its own).
    bool acquire()
    {
        if (insideWorker() || m_forked.load(std::memory_order_relaxed)) return false;
        bool expected = false;
        return m_busy.compare_exchange_strong(expected, true, std::memory_order_acquire);
    }
    void release() { m_busy.store(false, std::memory_order_release); }

    /// While acquired: runs task(work, t) for t in [1, threads) on the workers (started the first time they are
    /// needed; throws std::system_error, having posted nothing, when one cannot be) and returns; wait() waits for
    /// them.
    void post(int64_t threads, Task task, const void* work)
    {
        while (static_cast<int64_t>(m_slots.size()) < threads - 1) {
            Slot& slot = m_slots.emplace_back();
            try {
                std::thread([&slot] { serve(slot); }).detach();
            } catch (...) {
                m_slots.pop_back();  // no worker behind it
                throw;
            }
        }
        m_posted = threads - 1;
        for (int64_t k = 0; k < m_posted; ++k) {
            Slot& slot = m_slots[static_cast<size_t>(k)];
            slot.task = task;
            slot.work = work;
            slot.t = k + 1;
            slot.posted.fetch_add(1, std::memory_order_release);
            wake(slot.posted);
        }
    }
    void wait()
    {
        for (int64_t k = 0; k < m_posted; ++k) {
            Slot& slot = m_slots[static_cast<size_t>(k)];
            const uint32_t posted = slot.posted.load(std::memory_order_relaxed);
            awaitChange(slot.done, [posted](uint32_t done) { return done == posted; });
        }
        m_posted = 0;
    }

private:
    struct alignas(64) Slot {  // a cache line of its own: the caller and one worker write it
        std::atomic<uint32_t> posted{0};  ///< tasks posted to it
        std::atomic<uint32_t> done{0};    ///< tasks it finished
        Task task = nullptr;
        const void* work = nullptr;
        int64_t t = 0;
    };

    static bool& insideWorker()
    {
        static thread_local bool inside = false;
        return inside;
    }

    // Sleeps while value holds old (or until woken; at most ~1 s, a safety net). A futex of our own rather than
    // std::atomic::wait: the kernel compares and sleeps in one step, so no wake-up is ever lost, and no library
    // bookkeeping of waiters decides whether a wake-up is sent.
    static void sleepWhile(const std::atomic<uint32_t>& value, uint32_t old)
    {
#if defined(__linux__)
        static_assert(sizeof(std::atomic<uint32_t>) == sizeof(uint32_t));
        const timespec timeout{1, 0};
        ::syscall(SYS_futex, reinterpret_cast<const uint32_t*>(&value), FUTEX_WAIT_PRIVATE, old, &timeout, nullptr, 0);
#else
        (void)value;
        (void)old;
        std::this_thread::sleep_for(std::chrono::microseconds(50));
#endif
    }
    static void wake(std::atomic<uint32_t>& value)
    {
#if defined(__linux__)
        ::syscall(SYS_futex, reinterpret_cast<uint32_t*>(&value), FUTEX_WAKE_PRIVATE, 1, nullptr, nullptr, 0);
#else
        (void)value;
#endif
    }

    // Returns once ready(value) holds for `value`'s value: spins for up to ~50 µs, then sleeps until it changes.
    template <typename Ready>
    static uint32_t awaitChange(const std::atomic<uint32_t>& value, Ready&& ready)
    {
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::microseconds(50);
        for (uint32_t spins = 0;; ++spins) {
            const uint32_t now = value.load(std::memory_order_acquire);
            if (ready(now)) return now;
            if ((spins & 63) == 63 && std::chrono::steady_clock::now() > give_up) {
                sleepWhile(value, now);
            } else {
#if defined(__x86_64__) || defined(__i386__)
                __builtin_ia32_pause();
#endif
            }
        }
    }

    static void serve(Slot& slot)
    {
        insideWorker() = true;
        uint32_t seen = 0;
        for (;;) {
            seen = awaitChange(slot.posted, [seen](uint32_t posted) { return posted != seen; });
            slot.task(slot.work, slot.t);
            slot.done.store(seen, std::memory_order_release);
            wake(slot.done);
        }
    }

    std::atomic<bool> m_busy{false};
    std::atomic<bool> m_forked{false};
    std::deque<Slot> m_slots;  ///< one per worker; a deque: the workers hold references to theirs
    int64_t m_posted = 0;      ///< slots given the current loop's tasks
};

// Runs work(t) for each t in [1, threads) on another thread (the pool's, or its own) and work(0) on the calling
// thread, then waits.
template <typename Work>
void onThreads(int64_t threads, const Work& work)
{
    WorkerPool& pool = WorkerPool::instance();
    if (pool.acquire()) {
        struct Release {  // also on the way out of a throw (a body must not throw; the workers' tasks end first)
            WorkerPool& pool;
            ~Release()
            {
                pool.wait();
                pool.release();
            }
        } release{pool};
        pool.post(threads, [](const void* w, int64_t t) { (*static_cast<const Work*>(w))(t); }, &work);
        work(int64_t{0});
        return;
    }
    std::vector<std::thread> own;
    own.reserve(static_cast<size_t>(threads - 1));
    for (int64_t t = 1; t < threads; ++t) own.emplace_back([&work, t] { work(t); });
    work(int64_t{0});
    for (auto& thread : own) thread.join();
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
    static const int64_t hardware = std::max<int64_t>(1, std::thread::hardware_concurrency());  // reads /sys each call
    return hardware;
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
