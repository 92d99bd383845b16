# One GoogleTest executable per tests/<area>/test_*.cpp, so each area builds and runs alone.
include(GoogleTest)
# Executables whose suite shares one expensive fixture (SetUpTestSuite): one CTest test for the whole
# executable, so the fixture is built once, not once per test case (study_run runs a miniature study twice).
set(TMDOPT_WHOLE_EXECUTABLE_TESTS study_test_study_run)
file(GLOB_RECURSE TMDOPT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
foreach(src ${TMDOPT_TEST_SOURCES})
  get_filename_component(area ${src} DIRECTORY)
  get_filename_component(area ${area} NAME)
  get_filename_component(stem ${src} NAME_WE)
  set(target ${area}_${stem})
  add_executable(${target} ${src})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE tmdopt_study tmdopt_experiment tmdopt_journal tmdopt_problems tmdopt_optim tmdopt_vbtmd GTest::gtest GTest::gtest_main)
  if(target IN_LIST TMDOPT_WHOLE_EXECUTABLE_TESTS)
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES LABELS ${area})
  elseif(target STREQUAL "problems_test_nlopt_bbob_stops")
    # runs that used to hang inside NLopt: a regression fails in minutes, not at ctest's 1500 s default
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area} TIMEOUT 300)
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area})
  endif()
endforeach()

# tests/app runs the built tmdopt binary (its exit codes, messages and outputs), so it needs the binary first.
foreach(src ${TMDOPT_TEST_SOURCES})
  get_filename_component(area ${src} DIRECTORY)
  get_filename_component(area ${area} NAME)
  get_filename_component(stem ${src} NAME_WE)
  if(area STREQUAL "app")
    add_dependencies(app_${stem} tmdopt)
    target_compile_definitions(app_${stem} PRIVATE TMDOPT_CLI_PATH="$<TARGET_FILE:tmdopt>"
                               ${TMDOPT_CONFIG_DIR_DEFINITION})
  endif()
endforeach()
# tests/fuzz replays the kept fuzz inputs and the seeds through the fuzz entry points.
if(TARGET fuzz_test_fuzz_regressions)
  target_link_libraries(fuzz_test_fuzz_regressions PRIVATE tmdopt_fuzz_entry)
  target_compile_definitions(fuzz_test_fuzz_regressions PRIVATE TMDOPT_SOURCE_DIR="${TMDOPT_SOURCE_ROOT}")
endif()

# The bbob reference test reads COCO's values from tests/data (committed beside the tests); only this file
# gets the path, so every other object stays independent of where the checkout lies.
if(TARGET problems_test_bbob_reference)
  target_compile_definitions(problems_test_bbob_reference PRIVATE
                             TMDOPT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endif()

# results/README.md: every tagged number against the committed outputs in results/ (a hand-typed number
# that disagrees fails), and a fixture with one wrong number that the checker must catch.
set(TMDOPT_README_CHECK ${PROJECT_SOURCE_DIR}/scripts/check_readme_numbers.py)
add_test(NAME results_readme_numbers COMMAND /usr/bin/python3 ${TMDOPT_README_CHECK}
                                             ${PROJECT_SOURCE_DIR}/results/README.md)
add_test(NAME results_readme_numbers_catches_a_wrong_number
         COMMAND /usr/bin/python3 ${TMDOPT_README_CHECK} ${CMAKE_CURRENT_SOURCE_DIR}/results/wrong_number.md
                 --results ${PROJECT_SOURCE_DIR}/results)
set_tests_properties(results_readme_numbers results_readme_numbers_catches_a_wrong_number PROPERTIES LABELS results)
set_tests_properties(results_readme_numbers_catches_a_wrong_number PROPERTIES
                     PASS_REGULAR_EXPRESSION "1 of 3 tagged numbers disagree.*printed 2\\.099 but the outputs give 1\\.99")

# MPI (issue 12): the same outputs from one process and from mpirun -np 2 and 3 (tests/mpi/check_ranks.py:
# a batch optimiser on an analytic problem and on the miniature vbtmd case, a small campaign, the tiny
# study), and ranks > 0 write nothing. Without the MPI component each test says so and is skipped.
foreach(kind optimize optimize_vbtmd suite suite_resume study)
  if(TMDOPT_WITH_MPI)
    add_test(NAME mpi_ranks_${kind}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_ranks.py ${kind}
                     --tmdopt $<TARGET_FILE:tmdopt> --mpiexec ${MPIEXEC_EXECUTABLE} --ranks 2 3)
  else()
    add_test(NAME mpi_ranks_${kind}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_ranks.py --not-built)
  endif()
  set_tests_properties(mpi_ranks_${kind} PROPERTIES LABELS mpi SKIP_RETURN_CODE 77)
endforeach()
