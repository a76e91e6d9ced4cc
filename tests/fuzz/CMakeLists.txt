# The fuzz targets: the checkpoint loader, the policy blob loader and (with
# the app) the run-directory readers with the report behind them. The
# libFuzzer binaries are built by tools/fuzz (clang, -fsanitize=fuzzer);
# here only the regression runner, which replays each target's saved crash
# inputs and hand-made edge cases (regressions/TARGET/, edge-* the latter:
# empty, NUL bytes, huge numbers, ...) and a fresh seed corpus of real files
# in every test build (under ASan+UBSan in the asan preset, under qemu in
# cross builds: each test runs the binary directly, so ctest applies the
# emulator).
set(NASDQN_FUZZ_TARGETS checkpoint policy)
add_executable(fuzz_replay replay_inputs.cpp checkpoint_target.cpp policy_target.cpp)
target_link_libraries(fuzz_replay PRIVATE nasdqn::nasdqn nasdqn_test_warnings)
target_compile_definitions(fuzz_replay PRIVATE NASDQN_FUZZ_FIXTURES="${PROJECT_SOURCE_DIR}/tests/app/data/run-dir")
if(TARGET nasdqn_app_core)
  list(APPEND NASDQN_FUZZ_TARGETS run_dir)
  target_sources(fuzz_replay PRIVATE run_dir_target.cpp)
  target_link_libraries(fuzz_replay PRIVATE nasdqn_app_core)
  target_compile_definitions(fuzz_replay PRIVATE NASDQN_FUZZ_RUN_DIR)
endif()
foreach(t ${NASDQN_FUZZ_TARGETS})
  add_test(NAME fuzz_${t}_regressions COMMAND fuzz_replay ${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  add_test(NAME fuzz_${t}_seed_write COMMAND fuzz_replay ${t} --seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${t})
  add_test(NAME fuzz_${t}_seed_corpus COMMAND fuzz_replay ${t} ${CMAKE_CURRENT_BINARY_DIR}/seeds/${t})
  set_tests_properties(fuzz_${t}_seed_write PROPERTIES FIXTURES_SETUP fuzz_${t}_seeds)
  set_tests_properties(fuzz_${t}_seed_corpus PROPERTIES FIXTURES_REQUIRED fuzz_${t}_seeds)
  set_tests_properties(fuzz_${t}_regressions fuzz_${t}_seed_write fuzz_${t}_seed_corpus PROPERTIES LABELS "unit;fuzz")
endforeach()
