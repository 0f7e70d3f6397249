#include "policy/cluster/cluster.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#ifdef FG_HAVE_MPI
// The C API only: MPI's deprecated C++ bindings would otherwise come with the header.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace fg {

namespace {

ExchangeStats stats;
int rank_ = 0;
int size_ = 1;

#ifdef FG_HAVE_MPI
bool joined = false;

// An MPI launcher (OpenMPI's mpirun, or a PMI-based one such as srun) sets one of these.
bool started_by_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}
#endif

// The share of `rank` among `ranks`: contiguous, sizes differing by at most one.
std::pair<size_t, size_t> share_of(size_t count, int rank, int ranks) {
  const size_t n = static_cast<size_t>(ranks), r = static_cast<size_t>(rank);
  const size_t base = count / n, extra = count % n;
  const size_t first = r * base + std::min(r, extra);
  return {first, first + base + (r < extra ? 1 : 0)};
}

}  // namespace

void cluster_init(int* argc, char*** argv) {
#ifdef FG_HAVE_MPI
  if (joined || !started_by_launcher()) return;
  int provided = 0;
  // Only the main thread talks to MPI; rollout threads never do.
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  // Errors come back as codes, so a failure is one line of ours, not MPI's abort.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  joined = true;
#else
  (void)argc;
  (void)argv;
  // N copies of a build without MPI would each run the whole job and write the same files.
  const char* ranks = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!ranks) ranks = std::getenv("PMI_SIZE");
  if (ranks && std::atoi(ranks) > 1) {
    std::fprintf(stderr,
                 "fingergait: error: started by mpirun with %s ranks, but built without MPI "
                 "(FINGERGAIT_MPI=OFF or no MPI found); rebuild with libopenmpi-dev\n",
                 ranks);
    std::exit(2);
  }
#endif
}

void cluster_finalize() {
#ifdef FG_HAVE_MPI
  if (joined) MPI_Finalize();
  joined = false;
#endif
}

void cluster_abort(int code) {
#ifdef FG_HAVE_MPI
  if (joined) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

int cluster_rank() { return rank_; }
ExchangeStats cluster_exchange_stats() { return stats; }
int cluster_size() { return size_; }

double cluster_timeout() {
  const char* v = std::getenv("FINGERGAIT_MPI_TIMEOUT");
  const double t = v ? std::atof(v) : 0;
  return t > 0 ? t : 600;
}

std::pair<size_t, size_t> cluster_share(size_t count) { return share_of(count, rank_, size_); }

void cluster_exchange(void* bytes, size_t count, size_t block) {
  if (size_ == 1 || count == 0) return;
#ifdef FG_HAVE_MPI
  std::vector<int> counts(size_), displs(size_);
  for (int r = 0; r < size_; ++r) {
    const auto [first, last] = share_of(count, r, size_);
    counts[r] = static_cast<int>((last - first) * block);
    displs[r] = static_cast<int>(first * block);
  }
  MPI_Request request;
  if (MPI_Iallgatherv(MPI_IN_PLACE, 0, MPI_BYTE, bytes, counts.data(), displs.data(), MPI_BYTE,
                      MPI_COMM_WORLD, &request) != MPI_SUCCESS)
    throw ClusterError("MPI: the exchange between ranks failed to start");
  // Waiting with a deadline: a rank that died (or hangs) must end the run, not freeze it.
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration<double>(cluster_timeout());
  for (int done = 0;;) {
    if (MPI_Test(&request, &done, MPI_STATUS_IGNORE) != MPI_SUCCESS)
      throw ClusterError("MPI: the exchange between ranks failed (a rank died?)");
    if (done) {
      ++stats.exchanges;
      stats.bytes += static_cast<double>(count * block);
      stats.seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return;
    }
    if (std::chrono::steady_clock::now() > deadline)
      throw ClusterError("rank " + std::to_string(rank_) + ": no answer from the other ranks in " +
                         std::to_string(static_cast<int>(cluster_timeout())) +
                         " s (a rank died?); rerun with --resume to continue");
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
#else
  (void)bytes;
  (void)block;
#endif
}

}  // namespace fg
