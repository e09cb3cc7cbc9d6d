// framework/WorkerPool.h: every piece runs once whatever the thread count, a failing piece's exception reaches the
// caller, and a run asked from inside a piece is the serial loop.
#include "framework/WorkerPool.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

using kneesim::WorkerPool;

TEST_CASE("EveryPieceRunsOnceForAnyThreadCount") {
  for (const int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    CHECK(pool.threadCount() == threads);
    // Many short runs one after the other: a worker late for one run must not take a piece of the next.
    for (int run = 0; run < 2000; ++run) {
      const int count = 1 + run % 37;
      std::vector<std::atomic<int>> calls(static_cast<std::size_t>(count));
      for (auto& c : calls) c = 0;
      pool.run(count, [&](int k) { ++calls[static_cast<std::size_t>(k)]; });
      for (int k = 0; k < count; ++k) REQUIRE(calls[static_cast<std::size_t>(k)] == 1);
    }
  }
}

TEST_CASE("APiecesExceptionReachesTheCallerAfterThePiecesRun") {
  WorkerPool pool(2);
  std::atomic<int> ran{0};
  CHECK_THROWS_WITH(pool.run(50,
                             [&](int k) {
                               ++ran;
                               if (k == 7) throw std::runtime_error("piece 7");
                             }),
                    "piece 7");
  CHECK(ran == 50);
  // The pool goes on working.
  std::atomic<int> again{0};
  pool.run(10, [&](int) { ++again; });
  CHECK(again == 10);
}

TEST_CASE("ARunInsideAPieceIsSerial") {
  WorkerPool pool(2);
  std::atomic<int> inner{0};
  pool.run(4, [&](int) { pool.run(3, [&](int) { ++inner; }); });
  CHECK(inner == 12);
}

TEST_CASE("APoolNeedsAThread") { CHECK_THROWS_AS(WorkerPool(0), std::invalid_argument); }
