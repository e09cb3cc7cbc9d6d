#pragma once
// Threads that share independent pieces of one computation with the thread that asks for it (ModelBuildOptions::
// threads: the model's paths and the muscles' state derivatives, Model.h). run(count, fn) calls fn(k) once for every
// k in [0, count) and returns when all are done; the calling thread takes pieces too, and never waits for a worker
// that has not woken up: on a machine whose cores are busy with other jobs a late worker takes no piece and the caller
// does them all, so a run costs at most the serial time plus the hand-over (one atomic claim per piece). (The contact's
// pool, geometry/ContactThreadPool.h, waits for every worker to check in, a scheduler time slice on a loaded core, more
// than the whole of a muscle-state derivative here.) Which thread computes a piece changes nothing in its result, so
// results are those of the serial loop as long as the pieces are independent: each writes only its own outputs.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <type_traits>
#include <thread>
#include <vector>

namespace kneesim {

class WorkerPool {
 public:
  // threads >= 1 in all, the caller included (1: run() is the serial loop).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threadCount() const { return static_cast<int>(workers_.size()) + 1; }

  // f(k) for every k in [0, count) (count < 65536), spread over the threads; returns when all are done. An exception
  // thrown by f is rethrown here (the first one; the other pieces still run). A run() asked from inside a piece, or
  // while another thread's run() is in progress, is the serial loop.
  template <typename F>
  void run(int count, F&& f) {
    runPieces(count, [](void* c, int k) { (*static_cast<std::remove_reference_t<F>*>(c))(k); }, &f);
  }

 private:
  using Piece = void (*)(void* context, int k);
  void runPieces(int count, Piece fn, void* context);
  void workerLoop();
  void take(std::uint64_t generation);  // claims and runs pieces of `generation` until none is left
  void runOne(int k);

  std::vector<std::thread> workers_;
  std::mutex busy_;  // held by the run() in progress
  std::mutex mutex_;
  std::condition_variable wake_;
  std::uint64_t generation_ = 0;  // guarded by mutex_: the run the workers are woken for
  bool stop_ = false;
  // The pieces to claim: generation (high 32 bits), count (16 bits), next piece (low 16 bits), claimed by compare and
  // swap, so a worker late for one run cannot claim a piece of the next.
  std::atomic<std::uint64_t> claim_{0};
  std::atomic<int> done_{0};  // pieces finished in the present run
  Piece fn_ = nullptr;        // the present run's, written before its claim word is published
  void* context_ = nullptr;
  std::mutex errorMutex_;
  std::exception_ptr error_;
};

}  // namespace kneesim
