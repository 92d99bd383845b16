# The paper's comparison study (tmdopt study): config, method runs, tables, figure data. Every .cpp here
# belongs to the library.
file(GLOB TMDOPT_study_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmdopt_study STATIC ${TMDOPT_study_SOURCES})
target_include_directories(tmdopt_study PUBLIC ${TMDOPT_SOURCE_ROOT})
target_link_libraries(tmdopt_study PUBLIC tmdopt_problems tmdopt_optim tmdopt_vbtmd tmdopt_journal)
# Only the file that finds the plotting script gets the source path (objects stay path-independent).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/study_runner.cpp PROPERTIES
  COMPILE_DEFINITIONS "TMDOPT_SOURCE_DIR=\"${TMDOPT_SOURCE_ROOT}\"")
