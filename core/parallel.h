// Independent tasks side by side on the OpenMP threads, one task per thread at a time, with
// the results in index order: for runs too small to gain from threads inside them (a wave
// test on a few hundred disks), which then finish in about 1 / threads of the time. Each task
// computes what it would alone, so the results do not depend on the thread count. The first
// exception a task throws is rethrown once every task has ended (an exception may not leave
// a parallel region); SIGINT's is among them (core/interrupt.h).
#pragma once
#include <cstddef>
#include <exception>
#include <vector>

namespace granlab::parallel {

template <class T, class Task>
std::vector<T> map(std::size_t n, Task&& task) {
  std::vector<T> out(n);
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t i = 0; i < n; ++i) {
    try {
      out[i] = task(i);
    } catch (...) {
#pragma omp critical(granlab_parallel_map)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace granlab::parallel
