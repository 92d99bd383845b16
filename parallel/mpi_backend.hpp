#pragma once
// The backend session.cpp starts: the MPI implementation (mpi_backend.cpp, built with TMDOPT_MPI) or its
// absence (no_mpi_backend.cpp). No MPI type appears here.

#include <memory>

#include "parallel/communicator.hpp"

namespace tmdopt::parallel::backend {

/// True in a build with MPI.
bool available();
/// MPI_Init_thread (FUNNELED) and the world communicator. Only called when available().
std::unique_ptr<Communicator> start(int& argc, char**& argv);
/// MPI_Finalize.
void stop();

}  // namespace tmdopt::parallel::backend
