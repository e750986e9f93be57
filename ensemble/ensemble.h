// Ensembles of independent runs spread over MPI ranks (docs/scaling.md).
//
// The model is SPMD with a replicated driver: every rank runs the same deterministic driver
// (an NLopt study, a sweep's job list) and calls run_all at the same points; run_all gives task
// i to rank i % size, and every rank gets every task's result back in index order. A driver
// that reduces those results in index order (a mean over seeds 1..n) therefore forms the
// serial run's sums bit for bit, whatever the number of ranks, and every rank takes the same
// next step without rank 0 sending it: the optimiser's serial steps cost what they cost on one
// rank, and no message but the results' gather crosses the network.
//
// MPI is initialised only when the process was started by a launcher (mpirun, srun: the
// OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE variables; not the variables a child inherits
// from an Open MPI singleton parent such as pvbatch), so the same binary runs without mpirun
// as one rank and never touches MPI; a build without MPI (GRANLAB_MPI=OFF) is always one rank.
//
// A task that throws is recorded (TaskResult::ok false, its kind and message) and the others
// go on; SIGINT/SIGTERM (interrupt::Interrupted) is not a task's failure and ends the run. A
// run_all called from inside a task runs serially in that task's process, so a laboratory
// that averages over seeds may be called alone or as one task of a larger ensemble.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace granlab::ensemble {

// Once, first thing in main; finalize() before returning (both no-ops on one rank).
void init(int& argc, char**& argv);
void finalize();
// Ends every rank at once after a failure on one (MPI_Abort); on one rank it returns.
void abort_all(int exit_code);

int rank();
int size();
inline bool is_root() { return rank() == 0; }
// True when this build was made with MPI (a launcher can then give it more ranks).
bool built_with_mpi();

// What one task gave: numbers, or why it failed.
struct TaskResult {
  bool ok = true;
  std::string kind;              // when !ok: "unstable", "input", "result" or "failed"
  std::string message;           // when !ok: the exception's message
  std::vector<double> values;    // when ok
};

// How one process runs its share of a run_all's tasks: side by side on its threads_per_rank()
// threads (a small sample, whose kernels run on one thread anyway) or one after another with
// the threads inside each run (a large one; the default). The command decides from its
// sample's size (dem::runs_on_one_thread), reports it in its plan and passes it to each of its
// run_all calls, so a sweep and a study in one process never change each other's choice.
// Results do not depend on it: each task computes the same numbers on any thread.
struct Options {
  bool side_by_side = false;
};

// Runs task(0..n-1) spread over the ranks; every rank returns all n results in index order.
// Collective: every rank must call it with the same n.
std::vector<TaskResult> run_all(std::size_t n, const std::function<std::vector<double>(std::size_t)>& task,
                                const Options& options = {});

// Throws a failed task's error again, as the kind it was (UnstableError for "unstable", ...).
void rethrow(const TaskResult& r);

// Whether run_all with `options` runs tasks side by side here: asked for, and more than one
// thread per rank.
bool runs_side_by_side(const Options& options);
// "2 runs at a time on 2 threads" or "one run at a time, 2 threads inside it", per rank.
std::string describe_threads(const Options& options);

// Bytes this process has sent in run_all's gathers so far (its own results, packed).
std::size_t bytes_sent();

// Throws InputError `what` on every rank when `value` is not the same on every rank (a log a
// rank cannot see, a table that differs between nodes).
void require_same(const std::string& value, const std::string& what);

// The OpenMP threads each rank's kernels use: the cores of its node shared among the node's
// ranks unless OMP_NUM_THREADS says otherwise (set by init; docs/scaling.md).
int threads_per_rank();

}  // namespace granlab::ensemble
