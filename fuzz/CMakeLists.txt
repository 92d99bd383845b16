# The fuzz entry points (one per parser of outside input) are a library in every build, so that
# tests/fuzz replays the kept regression inputs; the libFuzzer executables only with TMDOPT_FUZZ (preset
# "fuzz": clang, -fsanitize=fuzzer,address,undefined), one per target, from one source.
add_library(tmdopt_fuzz_entry STATIC ${CMAKE_CURRENT_SOURCE_DIR}/entry_points.cpp
                                     ${CMAKE_CURRENT_SOURCE_DIR}/data_entry_points.cpp)
target_include_directories(tmdopt_fuzz_entry PUBLIC ${TMDOPT_SOURCE_ROOT})
target_link_libraries(tmdopt_fuzz_entry PUBLIC tmdopt_study tmdopt_experiment tmdopt_problems tmdopt_optim
                                             tmdopt_vbtmd tmdopt_base)

if(TMDOPT_FUZZ)
  set(TMDOPT_FUZZ_TARGETS json_text problem_spec optimizer_spec option_values case_config bridge_config
      vehicle_config campaign study_config points_csv point_objective ert_csv coco_folder ioh_folder manifest load_spec)
  foreach(name ${TMDOPT_FUZZ_TARGETS})
    add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/harness/fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE TMDOPT_FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE tmdopt_fuzz_entry)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  list(TRANSFORM TMDOPT_FUZZ_TARGETS PREPEND fuzz_)
  add_custom_target(fuzzers)
  add_dependencies(fuzzers ${TMDOPT_FUZZ_TARGETS})
endif()
