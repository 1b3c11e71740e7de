// run_parallel (parallel.hpp).
#include "parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace shadeproof::reference {

void run_parallel(std::size_t count, int threads, const std::function<void(double)>& progress,
                  double from, double to, const std::function<void(std::size_t)>& task) {
  if (count == 0) return;
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  std::atomic<std::size_t> done{0};
  auto body = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) {
                          task(i);
                          done.fetch_add(1, std::memory_order_relaxed);
                        }
                      });
  };
  if (!progress) {
    arena.execute(body);
    return;
  }
  std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  std::thread worker([&] {
    arena.execute(body);
    const std::lock_guard<std::mutex> lock(mutex);
    finished = true;
    finished_cv.notify_one();
  });
  std::unique_lock<std::mutex> lock(mutex);
  while (!finished) {
    finished_cv.wait_for(lock, std::chrono::milliseconds(100));
    const double fraction = static_cast<double>(done.load()) / static_cast<double>(count);
    lock.unlock();
    progress(from + (to - from) * fraction);
    lock.lock();
  }
  lock.unlock();
  worker.join();
}

}  // namespace shadeproof::reference
