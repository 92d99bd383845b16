#pragma once
// The one seam between tmdopt and MPI (parallel/): a communicator over the processes ("ranks") of one job
// that moves opaque bytes. Everything above (optim/, experiment/, study/, app/) speaks to this interface;
// only parallel/mpi_backend.cpp includes <mpi.h>, and it is compiled only when CMake found MPI
// (TMDOPT_MPI). Without MPI, or when tmdopt was not started by an MPI launcher, world() is the one-process
// communicator below: rank 0 of 1, every collective a copy.
//
// Contract of every collective: all ranks call it, in the same order, from one thread per process (the
// thread that made the Session; MPI_THREAD_FUNNELED). Bytes are opaque: callers encode (parallel/bytes.hpp,
// or CBOR for JSON, which keeps every double bit for bit).

#include <string>
#include <vector>

namespace tmdopt::parallel {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual unsigned rank() const = 0;
  virtual unsigned size() const = 0;
  bool is_root() const { return rank() == 0; }
  /// Rank 0 gets every rank's bytes in rank order; the other ranks get an empty vector.
  virtual std::vector<std::string> gather(const std::string& mine) const = 0;
  /// Every rank gets every rank's bytes, in rank order.
  virtual std::vector<std::string> all_gather(const std::string& mine) const = 0;
  /// Rank 0's bytes on every rank (the others' argument is ignored).
  virtual std::string broadcast(const std::string& from_root) const = 0;
  /// Ends every process of the job with exit status `code`: what a rank that failed calls when the others
  /// may be waiting for it in a collective (an exit alone could leave them waiting).
  [[noreturn]] virtual void abort(int code) const = 0;
};

/// One process: rank 0 of 1.
class SerialCommunicator final : public Communicator {
 public:
  unsigned rank() const override { return 0; }
  unsigned size() const override { return 1; }
  std::vector<std::string> gather(const std::string& mine) const override { return {mine}; }
  std::vector<std::string> all_gather(const std::string& mine) const override { return {mine}; }
  std::string broadcast(const std::string& from_root) const override { return from_root; }
  [[noreturn]] void abort(int code) const override;
};

/// A process-wide one-process communicator (the default of every function that takes one).
const Communicator& serial();

}  // namespace tmdopt::parallel
