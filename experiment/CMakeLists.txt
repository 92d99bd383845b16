# Experiments after COCO: a campaign's runner, its statistics (51 targets, ERT with bootstrap intervals,
# runtime ECDFs, fixed-budget view) and the COCO / IOHprofiler exporters. The statistics and exporters are
# pure functions of finished runs' histories; this library depends on optim only (problems come in
# through a registry). Every .cpp here belongs to the library.
file(GLOB TMDOPT_experiment_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmdopt_experiment STATIC ${TMDOPT_experiment_SOURCES})
target_include_directories(tmdopt_experiment PUBLIC ${TMDOPT_SOURCE_ROOT})
target_link_libraries(tmdopt_experiment PUBLIC tmdopt_optim tmdopt_journal)
