# Every .cpp in this folder belongs to the library (one job per file; no list to keep in step).
file(GLOB TMDOPT_optim_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmdopt_optim STATIC ${TMDOPT_optim_SOURCES})
target_include_directories(tmdopt_optim PUBLIC ${TMDOPT_SOURCE_ROOT})
target_link_libraries(tmdopt_optim PUBLIC tmdopt_base nlohmann_json::nlohmann_json Eigen3::Eigen NLopt::nlopt
                      Threads::Threads tmdopt_provenance tmdopt_parallel)
# The pagmo peers live in their own folder (optim/pagmo/) and link pagmo privately.
add_subdirectory(pagmo)
