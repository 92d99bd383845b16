# parallel/: the communicator interface (no MPI types) and its MPI backend, chosen at configure time.
# Only mpi_backend.cpp includes <mpi.h>; without MPI, no_mpi_backend.cpp stands in and the build works.
add_library(tmdopt_parallel STATIC communicator.cpp session.cpp)
target_include_directories(tmdopt_parallel PUBLIC ${TMDOPT_SOURCE_ROOT})
# bytes.hpp builds on base/byte_buffer.hpp (header only).
target_link_libraries(tmdopt_parallel PUBLIC tmdopt_base)
if(TMDOPT_WITH_MPI)
  target_sources(tmdopt_parallel PRIVATE mpi_backend.cpp)
  target_link_libraries(tmdopt_parallel PRIVATE MPI::MPI_CXX)
else()
  target_sources(tmdopt_parallel PRIVATE no_mpi_backend.cpp)
endif()
