// The OpenMP queries granlab makes, valid in a build without OpenMP (GRANLAB_OPENMP=OFF),
// where every region runs on one thread.
#pragma once
#ifdef _OPENMP
#include <omp.h>
#endif

namespace granlab::threads {

#ifdef _OPENMP
inline int max_threads() { return omp_get_max_threads(); }
inline int team_size() { return omp_get_num_threads(); }
inline int thread_id() { return omp_get_thread_num(); }
inline bool in_parallel() { return omp_in_parallel() != 0; }
inline void set_max_threads(int n) { omp_set_num_threads(n); }
#else
inline int max_threads() { return 1; }
inline int team_size() { return 1; }
inline int thread_id() { return 0; }
inline bool in_parallel() { return false; }
inline void set_max_threads(int) {}
#endif

}  // namespace granlab::threads
