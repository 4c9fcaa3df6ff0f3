#pragma once
// A fixed pool of worker threads for fork-join loops in the hot path (one Monte-Carlo
// decision is ~10 ms: starting threads per decision would cost more than it saves).
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fleetplay {

class ThreadPool {
 public:
  // `threads` workers in all, the calling thread included (1 = run inline).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls fn(worker) once on each of size() workers (worker 0 is the caller) and waits for
  // all of them. An exception of any call is rethrown here once all have returned (the
  // caller's first, else the first a worker threw); the pool stays usable.
  void run_on_all(const std::function<void(int worker)>& fn);

 private:
  void loop(int worker);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  long generation_ = 0;
  int pending_ = 0;
  std::exception_ptr worker_error_;
  bool stop_ = false;
};

}  // namespace fleetplay
