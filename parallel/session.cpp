#include "parallel/session.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "parallel/mpi_backend.hpp"

namespace tmdopt::parallel {

namespace {

std::unique_ptr<Communicator> g_world;  // set by a Session of an MPI launch

/// The number of processes an MPI launcher says it started (0 when none did): Open MPI's mpirun sets
/// OMPI_COMM_WORLD_SIZE; PMIx launchers (Open MPI ≥ 4, srun --mpi=pmix) PMIX_RANK; PMI-2 launchers (srun
/// --mpi=pmi2, MPICH's hydra) PMI_SIZE / PMI_RANK. A rank without a size counts as "some".
long launched_processes() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1L, std::strtol(v, nullptr, 10));
  for (const char* name : {"PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return 1;
  return 0;
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  const long n = launched_processes();
  if (n == 0) return;
  if (!backend::available()) {
    if (n > 1)
      throw std::runtime_error(
          "this tmdopt was built without MPI but started as " + std::to_string(n) +
          " processes by an MPI launcher; each would run alone and write the same outputs. " +
          mpi_help_text());
    return;
  }
  g_world = backend::start(argc, argv);
}

Session::~Session() {
  if (!g_world) return;
  g_world.reset();
  backend::stop();
}

const Communicator& world() {
  return g_world ? *g_world : serial();
}

bool mpi_built() {
  return backend::available();
}

std::string mpi_help_text() {
  if (backend::available())
    return "Several processes (MPI, Open MPI): mpirun -np N tmdopt suite|study|optimize ... spreads whole "
           "runs "
           "(suite, study) or the points of each batch (optimize) over N processes, each with --threads; "
           "rank 0 writes every output (README: one machine, a hostfile, Slurm srun).";
  return "Several processes (MPI): not in this build. Install Open MPI (apt-get install libopenmpi-dev "
         "openmpi-bin, or scripts/install-deps.sh) and reconfigure (cmake --preset release; the CMake option "
         "TMDOPT_MPI is on when MPI is found), then run mpirun -np N tmdopt ...";
}

}  // namespace tmdopt::parallel
