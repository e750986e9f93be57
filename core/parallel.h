// Independent tasks side by side on the OpenMP threads, one task per thread at a time, with
// the results in index order: for runs too small to gain from threads inside them (a wave
// test on a few hundred disks), which then finish in about 1 / threads of the time. Each task
// computes what it would alone, so the results do not depend on the thread count. The first
// exception a task throws is rethrown once every task has ended (an exception may not leave
// a parallel region); SIGINT's is among them (core/interrupt.h). `done`, when given, is called
// with each index and result as the task finishes, one call at a time (progress lines).
#pragma once
#include <cstddef>
#include <exception>
#include <vector>

namespace granlab::parallel {

struct NoProgress {
  template <class T>
  void operator()(std::size_t, const T&) const {}
};

template <class T, class Task, class Done = NoProgress>
std::vector<T> map(std::size_t n, Task&& task, Done&& done = {}) {
  std::vector<T> out(n);
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t i = 0; i < n; ++i) {
    try {
      out[i] = task(i);
#pragma omp critical(granlab_parallel_map)
      done(i, out[i]);
    } catch (...) {
#pragma omp critical(granlab_parallel_map)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace granlab::parallel
