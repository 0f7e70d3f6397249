#pragma once
// The processes of an MPI job (`mpirun -np N fingergait train|eval`): every rank runs the same
// program on the same data and seeds, so they stay in step; what is split (a generation's
// candidates, eval's goals) is computed by its owner and then exchanged, and every rank ends
// up with bitwise the same results as one process would compute. Rank 0 alone prints reports
// and writes files. Without MPI (built without it, or not started by mpirun) this is a
// cluster of one and every call is free. No MPI type appears here.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace fg {

/// A rank that stopped answering, or an MPI failure: one line for the user.
struct ClusterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Joins the MPI job when the process was started by an MPI launcher (else nothing happens);
/// call once from main before anything else uses the cluster. A build without MPI started as
/// one of several ranks prints one line and exits with status 2.
void cluster_init(int* argc, char*** argv);
/// Leaves the job (MPI_Finalize); nothing when cluster_init joined none.
void cluster_finalize();
/// Ends every rank of the job at once with `code` (MPI_Abort), or exits this process alone.
[[noreturn]] void cluster_abort(int code);

/// This process's rank, 0 when not in a job.
int cluster_rank();
/// Ranks in the job, 1 when not in a job.
int cluster_size();
/// True on rank 0, the one that prints and writes files.
inline bool cluster_leader() { return cluster_rank() == 0; }
/// Seconds a collective waits for the other ranks before ClusterError (FINGERGAIT_MPI_TIMEOUT,
/// default 600).
double cluster_timeout();

/// The items [first, second) of `count` this rank owns: contiguous, sizes differing by at most
/// one, rank order.
std::pair<size_t, size_t> cluster_share(size_t count);

/// Every rank passes `bytes` (count * block bytes) with its own share (cluster_share(count))
/// filled in; afterwards all of it is filled on every rank. Throws ClusterError when a rank
/// does not take part within cluster_timeout().
void cluster_exchange(void* bytes, size_t count, size_t block);

/// What the exchanges of this process cost so far: how many, bytes received, and seconds spent
/// in them (the transfer plus waiting for the slowest rank's share).
struct ExchangeStats {
  long exchanges = 0;
  double bytes = 0;
  double seconds = 0;
};
/// The exchanges so far (zero outside an MPI job).
ExchangeStats cluster_exchange_stats();

/// cluster_exchange over a vector of plain values (no pointers inside: sent as bytes between
/// copies of the same binary).
template <class T>
void cluster_exchange(std::vector<T>& items) {
  static_assert(!std::is_pointer_v<T>, "items are sent as bytes");
  cluster_exchange(items.data(), items.size(), sizeof(T));
}

}  // namespace fg
