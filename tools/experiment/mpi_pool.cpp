// MpiPool (see mpi_pool.h). Protocol of one batch, every rank in step:
//   root:   Bcast header {kind, n, payload bytes}; Bcast payload
//   all:    run tasks i = rank, rank + size, ... on this rank's threads
//   all:    Gather (result bytes, busy seconds) sizes; workers Send their
//           results to the root in chunks of at most 1 GiB
// kind 0 is "stop": serve() returns. Results travel as
//   [u8 ok][u64 length][bytes] per task, in index order within a rank.
#include "tools/experiment/mpi_pool.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#ifdef EFSIM_HAVE_MPI
// The C API only (Open MPI would pull in its deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace efsim::experiment {

namespace {

// Environment variables an MPI launcher sets in every process it starts:
// Open MPI's mpirun, and PMIx / PMI(2) as used by srun and other launchers.
const char* launcher_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* s = std::getenv(v)) return s;
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK")) return "?";
  return nullptr;
}

struct TaskResult {
  bool ok = false;
  std::string bytes;  // the result, or the error message
};

[[maybe_unused]] void put_u64(std::string& out, std::uint64_t v) {
  char b[8];
  std::memcpy(b, &v, 8);
  out.append(b, 8);
}

[[maybe_unused]] std::uint64_t get_u64(const std::string& in, std::size_t& at) {
  if (at + 8 > in.size()) throw std::runtime_error("MpiPool: truncated result message");
  std::uint64_t v;
  std::memcpy(&v, in.data() + at, 8);
  at += 8;
  return v;
}

}  // namespace

bool MpiPool::built() {
#ifdef EFSIM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

MpiPool::MpiPool(int rank, int size) : rank_(rank), size_(size), threads_(1), busy_(static_cast<std::size_t>(size), 0.0) {}

std::unique_ptr<MpiPool> MpiPool::join() {
  const char* size = launcher_size();
  if (!size) return nullptr;
#ifdef EFSIM_HAVE_MPI
  int provided = 0;
  // Only the main thread calls MPI; the tasks run on OpenMP threads.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, n = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  // A failure anywhere must end the whole job, not leave ranks waiting.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
  auto pool = std::unique_ptr<MpiPool>(new MpiPool(rank, n));
  pool->threads_ = pool->default_threads();
  return pool;
#else
  if (std::string(size) != "1")
    throw std::runtime_error(std::string("this efsim was built without MPI, but an MPI launcher started it (") +
                             size + " processes): install libopenmpi-dev and rebuild, or run it without mpirun/srun");
  return nullptr;
#endif
}

MpiPool::~MpiPool() {
#ifdef EFSIM_HAVE_MPI
  if (root()) finish();
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
#endif
}

int MpiPool::default_threads() const {
  int local = 1;
#ifdef EFSIM_HAVE_MPI
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &local);
  MPI_Comm_free(&node);
#endif
  return std::max(1, omp_get_num_procs() / std::max(1, local));
}

void MpiPool::finish() {
#ifdef EFSIM_HAVE_MPI
  if (!root() || finished_) return;
  finished_ = true;
  std::int64_t header[3] = {0, 0, 0};
  MPI_Bcast(header, 3, MPI_INT64_T, 0, MPI_COMM_WORLD);
#endif
}

std::vector<std::string> MpiPool::map(int kind, const std::string& payload, std::size_t n) {
  if (!root()) throw std::logic_error("MpiPool::map: only the root rank hands out batches");
  if (kind <= 0) throw std::logic_error("MpiPool::map: batch kinds are > 0");
  if (finished_) throw std::logic_error("MpiPool::map: the workers were released");
#ifdef EFSIM_HAVE_MPI
  std::int64_t header[3] = {kind, static_cast<std::int64_t>(n), static_cast<std::int64_t>(payload.size())};
  MPI_Bcast(header, 3, MPI_INT64_T, 0, MPI_COMM_WORLD);
  std::string copy = payload;
  constexpr std::size_t kChunk = std::size_t(1) << 30;
  for (std::size_t at = 0; at < copy.size(); at += kChunk)
    MPI_Bcast(copy.data() + at, static_cast<int>(std::min(kChunk, copy.size() - at)), MPI_BYTE, 0, MPI_COMM_WORLD);
#endif
  return run_share(kind, payload, n);
}

void MpiPool::serve(const std::map<int, Handler>& handlers) {
  if (root()) throw std::logic_error("MpiPool::serve: the root rank does not serve");
  handlers_ = handlers;
#ifdef EFSIM_HAVE_MPI
  while (true) {
    std::int64_t header[3] = {0, 0, 0};
    MPI_Bcast(header, 3, MPI_INT64_T, 0, MPI_COMM_WORLD);
    if (header[0] == 0) return;
    std::string payload(static_cast<std::size_t>(header[2]), '\0');
    constexpr std::size_t kChunk = std::size_t(1) << 30;
    for (std::size_t at = 0; at < payload.size(); at += kChunk)
      MPI_Bcast(payload.data() + at, static_cast<int>(std::min(kChunk, payload.size() - at)), MPI_BYTE, 0,
                MPI_COMM_WORLD);
    try {
      run_share(static_cast<int>(header[0]), payload, static_cast<std::size_t>(header[1]));
    } catch (const std::exception& e) {
      // Outside any task: the protocol itself broke on this rank.
      std::fprintf(stderr, "efsim: rank %d: %s\n", rank_, e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
#endif
}

std::vector<std::string> MpiPool::run_share(int kind, const std::string& payload, std::size_t n) {
  const auto t0 = std::chrono::steady_clock::now();
  // This rank's tasks: rank, rank + size, ...
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(rank_); i < n; i += static_cast<std::size_t>(size_)) mine.push_back(i);
  std::vector<TaskResult> results(mine.size());
  TaskFn fn;
  std::string setup_error;
  const auto h = handlers_.find(kind);
  if (h == handlers_.end()) {
    setup_error = "no handler for batch kind " + std::to_string(kind);
  } else {
    try {
      fn = h->second(payload);
    } catch (const std::exception& e) {
      setup_error = e.what();
    }
  }
  if (!setup_error.empty()) {
    for (auto& r : results) r = {false, setup_error};
  } else {
    const long m = static_cast<long>(mine.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_)
    for (long k = 0; k < m; ++k) {
      try {
        results[static_cast<std::size_t>(k)] = {true, fn(mine[static_cast<std::size_t>(k)])};
      } catch (const std::exception& e) {
        results[static_cast<std::size_t>(k)] = {false, e.what()};
      } catch (...) {
        results[static_cast<std::size_t>(k)] = {false, "unknown exception"};
      }
    }
  }
  const double busy = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<std::vector<TaskResult>> per_rank(static_cast<std::size_t>(size_));
#ifdef EFSIM_HAVE_MPI
  std::string message;
  for (auto& r : results) {
    message.push_back(r.ok ? 1 : 0);
    put_u64(message, r.bytes.size());
    message += r.bytes;
  }
  std::vector<std::int64_t> sizes(static_cast<std::size_t>(size_), 0);
  std::vector<double> busy_all(static_cast<std::size_t>(size_), 0.0);
  const std::int64_t my_size = static_cast<std::int64_t>(message.size());
  MPI_Gather(&my_size, 1, MPI_INT64_T, sizes.data(), 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  MPI_Gather(&busy, 1, MPI_DOUBLE, busy_all.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  constexpr std::size_t kChunk = std::size_t(1) << 30;
  if (!root()) {
    for (std::size_t at = 0; at < message.size(); at += kChunk)
      MPI_Send(message.data() + at, static_cast<int>(std::min(kChunk, message.size() - at)), MPI_BYTE, 0, 1,
               MPI_COMM_WORLD);
    return {};
  }
  for (int r = 0; r < size_; ++r) busy_[static_cast<std::size_t>(r)] += busy_all[static_cast<std::size_t>(r)];
  per_rank[0] = std::move(results);
  for (int r = 1; r < size_; ++r) {
    std::string in(static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)]), '\0');
    for (std::size_t at = 0; at < in.size(); at += kChunk)
      MPI_Recv(in.data() + at, static_cast<int>(std::min(kChunk, in.size() - at)), MPI_BYTE, r, 1, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
    std::size_t at = 0;
    while (at < in.size()) {
      TaskResult t;
      t.ok = in[at++] != 0;
      const std::uint64_t len = get_u64(in, at);
      if (at + len > in.size()) throw std::runtime_error("MpiPool: truncated result message from rank " + std::to_string(r));
      t.bytes.assign(in, at, len);
      at += len;
      per_rank[static_cast<std::size_t>(r)].push_back(std::move(t));
    }
  }
#else
  busy_[0] += busy;
  per_rank[0] = std::move(results);
#endif
  // Task i is entry i / size of rank i mod size; the first failure by index wins.
  std::vector<std::string> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = i % static_cast<std::size_t>(size_), k = i / static_cast<std::size_t>(size_);
    auto& got = per_rank[r];
    if (k >= got.size()) throw std::runtime_error("MpiPool: rank " + std::to_string(r) + " sent too few results");
    if (!got[k].ok) throw std::runtime_error("rank " + std::to_string(r) + ": " + got[k].bytes);
    out[i] = std::move(got[k].bytes);
  }
  return out;
}

}  // namespace efsim::experiment
