// Internal: independent tasks run on a few threads. Each task writes only its own results and the
// caller combines them in index order, so what comes out does not depend on the number of threads
// or on their timing, only on the tasks.
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace auxmesh::internal {

// The threads to use when `requested` are asked for (0: the hardware's, at least 1).
inline std::size_t thread_count(std::size_t requested) {
  if (requested > 0) return requested;
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? hardware : 1;
}

// Calls task(i, worker) once for every i in [0, count), in increasing i on each thread, on up to
// `threads` threads (the caller's is worker 0; worker < min(threads, count)). Returns once all are
// done; then rethrows the exception of the lowest i that threw, if any.
template <class Task>
void run_tasks(std::size_t count, std::size_t threads, Task&& task) {
  if (threads > count) threads = count;
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) task(i, std::size_t(0));
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(count);
  auto work = [&](std::size_t worker) {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        task(i, worker);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (std::size_t worker = 1; worker < threads; ++worker) {
    try {
      pool.emplace_back(work, worker);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the others take the tasks
    }
  }
  work(0);
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace auxmesh::internal
