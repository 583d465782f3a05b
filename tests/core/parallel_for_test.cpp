#include "core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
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

}  // namespace
