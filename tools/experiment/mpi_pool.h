// The ranks of an MPI job (mpirun, srun) as one pool of workers for batches
// of independent tasks. Rank 0 (the root) runs the program; every other rank
// only serves batches. A batch is one payload (broadcast to every rank) and
// n tasks; task i runs on rank i mod size (static, round-robin partition:
// see the README's MPI section for the measurement behind it), on that rank's
// threads, and its result bytes are gathered to the root in index order, so
// what the root sees never depends on the number of ranks.
//
// Built with MPI when CMake finds it (EFSIM_MPI); without it, or when the
// process was not started by an MPI launcher, join() returns nullptr and the
// caller runs alone as before.
#pragma once
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace efsim::experiment {

class MpiPool {
 public:
  // One task of a batch: index -> result bytes. Called from several threads
  // at once; an exception fails the run with "rank R: message".
  using TaskFn = std::function<std::string(std::size_t index)>;
  // Decodes a batch's payload once per rank and returns its task function.
  using Handler = std::function<TaskFn(const std::string& payload)>;

  // True if this binary was built with MPI.
  static bool built();
  // The pool, when this process was started by mpirun / srun (and MPI is
  // built); nullptr otherwise. Initializes MPI; the pool finalizes it.
  static std::unique_ptr<MpiPool> join();

  ~MpiPool();  // root: releases the workers (finish()); every rank: MPI_Finalize
  MpiPool(const MpiPool&) = delete;
  MpiPool& operator=(const MpiPool&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  // Threads per rank for --jobs 0: the cores of this node shared among the
  // ranks on it (at least 1).
  int default_threads() const;
  void set_threads(int threads) { threads_ = threads; }

  // Root only. Runs tasks 0..n-1 of handler `kind` over every rank; returns
  // their results in index order. Throws std::runtime_error "rank R: message"
  // for the failed task of lowest index (after every rank has finished).
  std::vector<std::string> map(int kind, const std::string& payload, std::size_t n);
  // Workers only: serves batches until the root finishes, then returns. A
  // failure outside a task (a bad payload) aborts the whole job with its message.
  void serve(const std::map<int, Handler>& handlers);
  // Root only: releases the workers from serve(). Idempotent.
  void finish();
  // Root: the root's handlers, used for the root's own share of each batch.
  void set_handlers(std::map<int, Handler> handlers) { handlers_ = std::move(handlers); }

  // Seconds each rank spent on tasks, summed over every batch so far (root
  // only; for the load balance line of the log).
  const std::vector<double>& busy_seconds() const { return busy_; }

 private:
  MpiPool(int rank, int size);
  // Every rank: runs this rank's share of the batch and gathers to the root.
  std::vector<std::string> run_share(int kind, const std::string& payload, std::size_t n);
  int rank_ = 0, size_ = 1, threads_ = 1;
  bool finished_ = false;
  std::map<int, Handler> handlers_;
  std::vector<double> busy_;
};

}  // namespace efsim::experiment
