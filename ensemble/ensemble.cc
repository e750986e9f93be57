#include "ensemble/ensemble.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <thread>

#ifdef GRANLAB_WITH_MPI
#include <mpi.h>
#endif

#include "core/errors.h"
#include "core/interrupt.h"
#include "core/threads.h"

namespace granlab::ensemble {

namespace {

int g_rank = 0, g_size = 1, g_threads = 0;
bool g_mpi = false;
std::size_t g_bytes_sent = 0;
// run_all calls nested inside a task: they run serially in the task's process.
thread_local int t_depth = 0;

// Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE; other launchers (srun, hydra) PMIX_RANK or
// PMI_*. A process that initialised MPI without a launcher (an Open MPI singleton: pvbatch,
// a Python with mpi4py) has PMIX_RANK and OMPI_MCA_ess=singleton in its own environment, and a
// granlab it starts inherits them without being anyone's rank: it runs without MPI.
bool launched_by_mpi() {
  if (std::getenv("OMPI_COMM_WORLD_SIZE")) return true;
  const char* ess = std::getenv("OMPI_MCA_ess");
  if (ess && std::strcmp(ess, "singleton") == 0) return false;
  for (const char* v : {"PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

// Results travel as bytes: ok, kind, message, values, each length-prefixed.
void put_u32(std::string& b, std::uint32_t v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); }
std::uint32_t get_u32(const char*& p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  p += sizeof v;
  return v;
}
void pack(std::string& b, const TaskResult& r) {
  b.push_back(r.ok ? 1 : 0);
  put_u32(b, std::uint32_t(r.kind.size()));
  b += r.kind;
  put_u32(b, std::uint32_t(r.message.size()));
  b += r.message;
  put_u32(b, std::uint32_t(r.values.size()));
  b.append(reinterpret_cast<const char*>(r.values.data()), r.values.size() * sizeof(double));
}
TaskResult unpack(const char*& p) {
  TaskResult r;
  r.ok = *p++ != 0;
  std::uint32_t n = get_u32(p);
  r.kind.assign(p, n);
  p += n;
  n = get_u32(p);
  r.message.assign(p, n);
  p += n;
  n = get_u32(p);
  r.values.resize(n);
  if (n > 0) std::memcpy(r.values.data(), p, n * sizeof(double));  // a failed task has none (data() may be null)
  p += n * sizeof(double);
  return r;
}

TaskResult run_one(const std::function<std::vector<double>(std::size_t)>& task, std::size_t i) {
  TaskResult r;
  ++t_depth;
  try {
    r.values = task(i);
  } catch (const interrupt::Interrupted&) {
    --t_depth;
    throw;
  } catch (const UnstableError& e) {
    r = {false, "unstable", e.what(), {}};
  } catch (const InputError& e) {
    r = {false, "input", e.what(), {}};
  } catch (const ResultError& e) {
    r = {false, "result", e.what(), {}};
  } catch (const std::exception& e) {
    r = {false, "failed", e.what(), {}};
  }
  --t_depth;
  return r;
}

// This process's tasks (first, first + stride, ...) into out, side by side on the threads when
// asked. An interruption inside a thread is carried out of the parallel region and rethrown.
void run_share(const std::function<std::vector<double>(std::size_t)>& task, std::size_t first, std::size_t stride,
               const Options& options, std::vector<TaskResult>& out) {
  const std::size_t n = out.size();
  const auto count = std::ptrdiff_t(first < n ? (n - first + stride - 1) / stride : 0);
  const int threads =
      options.side_by_side ? std::min<int>(threads_per_rank(), int(std::max<std::ptrdiff_t>(1, count))) : 1;
  if (threads <= 1) {
    for (std::size_t i = first; i < n; i += stride) out[i] = run_one(task, i);
    return;
  }
  std::exception_ptr stop;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    const std::size_t i = first + std::size_t(k) * stride;
    try {
      out[i] = run_one(task, i);
    } catch (...) {
#pragma omp critical(granlab_ensemble_stop)
      stop = std::current_exception();
    }
  }
  if (stop) std::rethrow_exception(stop);
}

#ifdef GRANLAB_WITH_MPI
// Every rank's packed bytes, concatenated in rank order, on every rank.
std::string all_gather(const std::string& mine, std::vector<int>& counts) {
  const int n = int(mine.size());
  counts.assign(std::size_t(g_size), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> offsets(std::size_t(g_size), 0);
  for (int r = 1; r < g_size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::string all(std::size_t(offsets.back() + counts.back()), '\0');
  MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
  g_bytes_sent += mine.size();
  return all;
}

int ranks_on_this_node() {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int n = 1;
  MPI_Comm_size(node, &n);
  MPI_Comm_free(&node);
  return n;
}
#endif

}  // namespace

void init(int& argc, char**& argv) {
#ifdef GRANLAB_WITH_MPI
  if (launched_by_mpi()) {
    int provided = 0;
    // Only the main thread calls MPI; OpenMP threads run the kernels between the calls.
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    g_mpi = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    // The node's cores shared among its ranks: two ranks of two threads each on two cores
    // would thrash (results do not depend on the thread count; dem kernels are bit-identical).
    const int local = ranks_on_this_node();
    if (local > 1 && !std::getenv("OMP_NUM_THREADS"))
      threads::set_max_threads(std::max(1, int(std::thread::hardware_concurrency()) / local));
  }
#endif
  g_threads = threads::max_threads();
}

void finalize() {
#ifdef GRANLAB_WITH_MPI
  if (g_mpi) MPI_Finalize();
  g_mpi = false;
#endif
}

void abort_all(int exit_code) {
#ifdef GRANLAB_WITH_MPI
  if (g_mpi && g_size > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
}

int rank() { return g_rank; }
int size() { return g_size; }
std::size_t bytes_sent() { return g_bytes_sent; }
int threads_per_rank() { return g_threads > 0 ? g_threads : threads::max_threads(); }

bool runs_side_by_side(const Options& options) { return options.side_by_side && threads_per_rank() > 1; }

std::string describe_threads(const Options& options) {
  const std::string t = std::to_string(threads_per_rank());
  return runs_side_by_side(options) ? t + " runs at a time on " + t + " threads"
                             : "one run at a time, " + t + " thread(s) inside it";
}

bool built_with_mpi() {
#ifdef GRANLAB_WITH_MPI
  return true;
#else
  return false;
#endif
}

std::vector<TaskResult> run_all(std::size_t n, const std::function<std::vector<double>(std::size_t)>& task,
                                const Options& options) {
  std::vector<TaskResult> out(n);
  if (t_depth > 0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = run_one(task, i);
    return out;
  }
  if (g_size == 1) {
    run_share(task, 0, 1, options, out);
    return out;
  }
#ifdef GRANLAB_WITH_MPI
  const auto ranks = std::size_t(g_size);
  run_share(task, std::size_t(g_rank), ranks, options, out);
  std::string mine;
  for (std::size_t i = std::size_t(g_rank); i < n; i += ranks) pack(mine, out[i]);
  std::vector<int> counts;
  const std::string all = all_gather(mine, counts);
  const char* p = all.data();
  for (std::size_t r = 0; r < ranks; ++r)
    for (std::size_t i = r; i < n; i += ranks) out[i] = unpack(p);
#endif
  return out;
}

void rethrow(const TaskResult& r) {
  if (r.ok) return;
  if (r.kind == "unstable") throw UnstableError(r.message);
  if (r.kind == "input") throw InputError(r.message);
  if (r.kind == "result") throw ResultError(r.message);
  throw std::runtime_error(r.message);
}

void require_same(const std::string& value, const std::string& what) {
  if (g_size == 1) return;
#ifdef GRANLAB_WITH_MPI
  std::vector<int> counts;
  const std::string all = all_gather(value, counts);
  std::size_t at = 0;
  for (int r = 0; r < g_size; ++r) {
    if (all.compare(at, std::size_t(counts[r]), value) != 0)
      throw InputError(what + " (rank " + std::to_string(r) + " sees otherwise than rank " + std::to_string(g_rank) +
                       ")");
    at += std::size_t(counts[r]);
  }
#endif
}

}  // namespace granlab::ensemble
