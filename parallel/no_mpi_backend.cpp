// The backend of a build without MPI (CMake did not find it, or -DTMDOPT_MPI=OFF): there is none.
#include <stdexcept>

#include "parallel/mpi_backend.hpp"

namespace tmdopt::parallel::backend {

bool available() {
  return false;
}
std::unique_ptr<Communicator> start(int&, char**&) {
  throw std::logic_error("parallel: this build has no MPI backend");
}
void stop() {}

}  // namespace tmdopt::parallel::backend
