#pragma once
// The process's place in an MPI job. A Session, made once at the top of main(), starts MPI when tmdopt
// was started by an MPI launcher (mpirun / mpiexec / srun: they set OMPI_COMM_WORLD_SIZE, PMIX_RANK or
// PMI_RANK) and this build has MPI; it finalises MPI when it ends. Started any other way, tmdopt is one
// process and never touches MPI (no singleton start-up, no daemon). world() is the job's communicator.

#include <string>

#include "parallel/communicator.hpp"

namespace tmdopt::parallel {

class Session {
 public:
  /// Starts MPI as above. Throws std::runtime_error when an MPI launcher started several processes but
  /// this build has no MPI (each would believe it is alone and write the same outputs).
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

/// The job's communicator: MPI's world inside a Session of an MPI launch, else a one-process one.
const Communicator& world();

/// Whether this build has the MPI component (CMake option TMDOPT_MPI, on when Open MPI was found).
bool mpi_built();

/// The text `tmdopt --help` ends with: how to run on several processes, or how to get MPI.
std::string mpi_help_text();

}  // namespace tmdopt::parallel
