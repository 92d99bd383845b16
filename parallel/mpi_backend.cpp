// The MPI backend (Open MPI from Debian's libopenmpi-dev; any MPI-3 library would do): the world
// communicator's collectives on bytes. The only file of tmdopt that includes <mpi.h>.
//
// Each collective sends the byte counts first (MPI_Gather / MPI_Allgather / MPI_Bcast of one long long),
// then the bytes (MPI_Gatherv / MPI_Allgatherv / MPI_Bcast of MPI_BYTE). MPI counts and displacements are
// int, so one collective moves at most INT_MAX bytes in total; more is refused with an error rather than
// truncated (the callers gather finished runs, far below that).
#include <mpi.h>

#include <climits>
#include <numeric>
#include <stdexcept>

#include "parallel/mpi_backend.hpp"

namespace tmdopt::parallel::backend {

namespace {

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw std::runtime_error(std::string("parallel: ") + what + " failed: " + std::string(text, length));
}

/// Counts and displacements (int, as MPI wants them) of byte blocks of the given sizes.
void layout(const std::vector<long long>& sizes, std::vector<int>& counts, std::vector<int>& displs) {
  counts.resize(sizes.size());
  displs.resize(sizes.size());
  long long offset = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (offset + sizes[i] > INT_MAX)
      throw std::runtime_error("parallel: a collective of " + std::to_string(offset + sizes[i]) +
                               " bytes exceeds MPI's int counts (" + std::to_string(INT_MAX) + ")");
    counts[i] = static_cast<int>(sizes[i]);
    displs[i] = static_cast<int>(offset);
    offset += sizes[i];
  }
}

std::vector<std::string> split(const std::string& all, const std::vector<int>& counts,
                               const std::vector<int>& displs) {
  std::vector<std::string> out(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) out[i] = all.substr(displs[i], counts[i]);
  return out;
}

class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator() {
    int r = 0, s = 1;
    check(MPI_Comm_rank(MPI_COMM_WORLD, &r), "MPI_Comm_rank");
    check(MPI_Comm_size(MPI_COMM_WORLD, &s), "MPI_Comm_size");
    rank_ = static_cast<unsigned>(r);
    size_ = static_cast<unsigned>(s);
  }
  unsigned rank() const override { return rank_; }
  unsigned size() const override { return size_; }

  std::vector<std::string> gather(const std::string& mine) const override {
    const long long n = static_cast<long long>(mine.size());
    std::vector<long long> sizes(rank_ == 0 ? size_ : 0);
    check(MPI_Gather(&n, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Gather");
    std::vector<int> counts, displs;
    std::string all;
    if (rank_ == 0) {
      layout(sizes, counts, displs);
      all.resize(std::accumulate(sizes.begin(), sizes.end(), 0LL));
    }
    if (n > INT_MAX)
      throw std::runtime_error("parallel: " + std::to_string(n) + " bytes exceed MPI's int count");
    check(MPI_Gatherv(mine.data(), static_cast<int>(n), MPI_BYTE, all.data(), counts.data(), displs.data(),
                      MPI_BYTE, 0, MPI_COMM_WORLD),
          "MPI_Gatherv");
    if (rank_ != 0) return {};
    return split(all, counts, displs);
  }

  std::vector<std::string> all_gather(const std::string& mine) const override {
    const long long n = static_cast<long long>(mine.size());
    std::vector<long long> sizes(size_);
    check(MPI_Allgather(&n, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD),
          "MPI_Allgather");
    std::vector<int> counts, displs;
    layout(sizes, counts, displs);
    std::string all(static_cast<std::size_t>(std::accumulate(sizes.begin(), sizes.end(), 0LL)), '\0');
    check(MPI_Allgatherv(mine.data(), static_cast<int>(n), MPI_BYTE, all.data(), counts.data(), displs.data(),
                         MPI_BYTE, MPI_COMM_WORLD),
          "MPI_Allgatherv");
    return split(all, counts, displs);
  }

  std::string broadcast(const std::string& from_root) const override {
    long long n = rank_ == 0 ? static_cast<long long>(from_root.size()) : 0;
    check(MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
    if (n > INT_MAX)
      throw std::runtime_error("parallel: a broadcast of " + std::to_string(n) +
                               " bytes exceeds MPI's int count");
    std::string out = rank_ == 0 ? from_root : std::string(static_cast<std::size_t>(n), '\0');
    check(MPI_Bcast(out.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
    return out;
  }

  [[noreturn]] void abort(int code) const override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);  // MPI_Abort does not return; in case it did
  }

 private:
  unsigned rank_ = 0;
  unsigned size_ = 1;
};

}  // namespace

bool available() {
  return true;
}

std::unique_ptr<Communicator> start(int& argc, char**& argv) {
  int provided = 0;
  // FUNNELED: worker threads compute, only the main thread calls MPI (parallel/communicator.hpp).
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("parallel: the MPI library offers no MPI_THREAD_FUNNELED support");
  return std::make_unique<MpiCommunicator>();
}

void stop() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace tmdopt::parallel::backend
