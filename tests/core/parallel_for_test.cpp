#include "core/parallel_for.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace {

// Sets the thread limit for one test and puts the default back after it.
struct ThreadLimit {
    explicit ThreadLimit(int threads) { fp::setThreadLimit(threads); }
    ~ThreadLimit() { fp::setThreadLimit(0); }
};

TEST(ParallelForPieces, VisitsEveryIndexOnceAndTheFirstPieceOnTheCallingThread)
{
    for (const int threads : {1, 2, 3}) {
        const ThreadLimit limit(threads);
        for (const int64_t count : {int64_t{0}, int64_t{1}, int64_t{5}, int64_t{8}, int64_t{4097}, int64_t{100000}}) {
            for (const int64_t min_per_piece : {int64_t{1}, int64_t{4096}}) {
                SCOPED_TRACE(std::to_string(threads) + " threads, " + std::to_string(count) + " items, pieces of " +
                             std::to_string(min_per_piece));
                std::vector<std::atomic<int>> visits(static_cast<size_t>(count));
                std::atomic<bool> first_on_caller{count == 0};
                const auto caller = std::this_thread::get_id();
                fp::parallelForPieces(count, [&](int64_t begin, int64_t end) {
                    EXPECT_TRUE(begin < end || (begin == 0 && count == 0)) << begin << ".." << end;
                    if (begin == 0) first_on_caller = std::this_thread::get_id() == caller;
                    for (int64_t i = begin; i < end; ++i) ++visits[static_cast<size_t>(i)];
                }, min_per_piece);
                for (int64_t i = 0; i < count; ++i) ASSERT_EQ(visits[static_cast<size_t>(i)].load(), 1) << "index " << i;
                EXPECT_TRUE(first_on_caller.load());
            }
        }
    }
}

// While the calling thread is held in the first piece, the other thread takes every other piece (a static split
// would leave the caller's share waiting for it, and the first piece would wait out its timeout).
TEST(ParallelForPieces, AFreeThreadTakesThePiecesABusyOneHasNotStarted)
{
    const ThreadLimit limit(2);
    constexpr int64_t kPieces = 2 * fp::kPiecesPerThread;
    std::atomic<int64_t> others_done{0};
    std::mutex lock;
    std::vector<std::thread::id> ran_by(kPieces);
    bool waited_out = false;
    fp::parallelForPieces(kPieces, [&](int64_t begin, int64_t end) {
        ASSERT_EQ(end, begin + 1);
        if (begin == 0) {
            const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
            while (others_done.load() < kPieces - 1 && std::chrono::steady_clock::now() < give_up)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            waited_out = others_done.load() < kPieces - 1;
        } else {
            ++others_done;
        }
        const std::lock_guard<std::mutex> guard(lock);
        ran_by[static_cast<size_t>(begin)] = std::this_thread::get_id();
    }, 1);
    EXPECT_FALSE(waited_out);
    EXPECT_EQ(others_done.load(), kPieces - 1);
    EXPECT_EQ(ran_by[0], std::this_thread::get_id());
    for (int64_t p = 1; p < kPieces; ++p) EXPECT_NE(ran_by[static_cast<size_t>(p)], ran_by[0]) << "piece " << p;
}

// The threads beside the caller are kept from one loop to the next (starting one cost ~50 µs here, ~130 times a
// conversion), and a loop asking for more threads than have run so far gets more.
TEST(ParallelFor, ConsecutiveLoopsRunOnTheSameOtherThreads)
{
    const auto othersOf = [](int threads) {
        const ThreadLimit limit(threads);
        std::mutex lock;
        std::set<pid_t> ids;  // kernel thread ids: glibc hands an exited thread's pthread_t to the next one
        fp::parallelFor(threads, [&](int64_t, int64_t) {
            const std::lock_guard<std::mutex> guard(lock);
            ids.insert(gettid());
        }, 1);
        ids.erase(gettid());
        return ids;
    };
    const std::set<pid_t> first = othersOf(2);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(othersOf(2), first);
    const std::set<pid_t> three = othersOf(3);
    ASSERT_EQ(three.size(), 2u);
    EXPECT_TRUE(three.count(*first.begin()) == 1) << "the worker of the loops before takes part";
    EXPECT_EQ(othersOf(3), three);
}

// A child of fork() has none of the kept threads; its loops run on threads of their own (waiting for the parent's
// would hang it: the killed-export tests did).
TEST(ParallelFor, ALoopInAChildOfForkCompletes)
{
    const ThreadLimit limit(2);
    std::atomic<int64_t> sum{0};
    fp::parallelFor(1000, [&](int64_t b, int64_t e) { sum += e - b; }, 1);  // the parent's threads exist
    ASSERT_EQ(sum.load(), 1000);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::alarm(20);  // a hang ends in SIGALRM, which the parent sees
        std::atomic<int64_t> in_child{0};
        fp::parallelFor(1000, [&](int64_t b, int64_t e) { in_child += e - b; }, 1);
        ::_exit(in_child.load() == 1000 ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}

// A loop started inside a loop (on the caller's range and on another thread's) and loops on two threads at once
// each visit every index once: the kept threads serve one loop at a time, the others start their own.
TEST(ParallelFor, NestedAndConcurrentLoopsVisitEveryIndexOnce)
{
    const ThreadLimit limit(2);
    constexpr int64_t kOuter = 4, kInner = 3000;
    std::vector<std::atomic<int>> visits(kOuter * kInner);
    fp::parallelFor(kOuter, [&](int64_t begin, int64_t end) {
        for (int64_t o = begin; o < end; ++o)
            fp::parallelFor(kInner, [&](int64_t b, int64_t e) {
                for (int64_t i = b; i < e; ++i) ++visits[static_cast<size_t>(o * kInner + i)];
            }, 1);
    }, 1);
    for (size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i].load(), 1) << "index " << i;

    constexpr int kLoops = 200;
    std::vector<std::atomic<int>> counts(2 * kInner);
    std::vector<std::thread> callers;
    for (int c = 0; c < 2; ++c)
        callers.emplace_back([&counts, c] {
            for (int loop = 0; loop < kLoops; ++loop)
                fp::parallelForPieces(kInner, [&](int64_t b, int64_t e) {
                    for (int64_t i = b; i < e; ++i) ++counts[static_cast<size_t>(c * kInner + i)];
                }, 1);
        });
    for (auto& caller : callers) caller.join();
    for (size_t i = 0; i < counts.size(); ++i) ASSERT_EQ(counts[i].load(), kLoops) << "index " << i;
}

}  // namespace
