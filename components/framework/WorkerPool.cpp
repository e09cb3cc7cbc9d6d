#include "framework/WorkerPool.h"

#include <stdexcept>
#include <string>

namespace kneesim {

namespace {
thread_local bool inPiece = false;  // this thread runs a piece: a nested run() is serial
constexpr std::uint64_t pack(std::uint64_t generation, int count, int next) {
  return (generation << 32) | (static_cast<std::uint64_t>(count) << 16) | static_cast<std::uint64_t>(next);
}
}  // namespace

WorkerPool::WorkerPool(int threads) {
  if (threads < 1) throw std::invalid_argument("WorkerPool: threads must be >= 1, got " + std::to_string(threads));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::runOne(int k) {
  inPiece = true;
  try {
    fn_(context_, k);
  } catch (...) {
    std::lock_guard<std::mutex> lock(errorMutex_);
    if (!error_) error_ = std::current_exception();
  }
  inPiece = false;
  done_.fetch_add(1, std::memory_order_release);
}

void WorkerPool::take(std::uint64_t generation) {
  std::uint64_t c = claim_.load(std::memory_order_acquire);
  for (;;) {
    if ((c >> 32) != (generation & 0xffffffffu)) return;  // another run's word
    const int count = static_cast<int>((c >> 16) & 0xffff), next = static_cast<int>(c & 0xffff);
    if (next >= count) return;
    if (claim_.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel, std::memory_order_acquire)) {
      runOne(next);  // the run cannot end before this piece is done, so fn_ and context_ are its own
      c = claim_.load(std::memory_order_acquire);
    }
  }
}

void WorkerPool::runPieces(int count, Piece fn, void* context) {
  if (count <= 0) return;
  if (count > 0xffff) throw std::invalid_argument("WorkerPool::run: at most 65535 pieces, got " + std::to_string(count));
  std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
  if (workers_.empty() || count == 1 || inPiece || !busy.owns_lock()) {
    for (int k = 0; k < count; ++k) fn(context, k);
    return;
  }
  fn_ = fn;
  context_ = context;
  error_ = nullptr;
  done_.store(0, std::memory_order_relaxed);
  std::uint64_t generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation = ++generation_;
    claim_.store(pack(generation & 0xffffffffu, count, 0), std::memory_order_release);
  }
  wake_.notify_all();
  take(generation);
  // Only pieces a worker has claimed are left: it is running, so this wait is short.
  while (done_.load(std::memory_order_acquire) < count) std::this_thread::yield();
  if (error_) std::rethrow_exception(error_);
}

void WorkerPool::workerLoop() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    take(seen);
  }
}

}  // namespace kneesim
