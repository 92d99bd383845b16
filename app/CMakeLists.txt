# The tmdopt command line: main.cpp plus one cmd_*.cpp per subcommand.
file(GLOB TMDOPT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tmdopt ${TMDOPT_APP_SOURCES})
target_link_libraries(tmdopt PRIVATE tmdopt_study tmdopt_experiment tmdopt_journal tmdopt_problems tmdopt_optim tmdopt_vbtmd CLI11::CLI11)
target_include_directories(tmdopt PRIVATE ${TMDOPT_SOURCE_ROOT})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cmd_suite.cpp PROPERTIES
  COMPILE_DEFINITIONS "${TMDOPT_CONFIG_DIR_DEFINITION}")
