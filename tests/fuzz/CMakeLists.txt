# The checkpoint loader's fuzz target. The libFuzzer binary is built by
# tools/fuzz (clang, -fsanitize=fuzzer); here only the regression runner,
# which replays the saved crash inputs and a fresh seed corpus in every test
# build (under ASan+UBSan in the asan preset, under qemu in cross builds:
# each test runs the binary directly, so ctest applies the emulator).
add_executable(fuzz_replay replay_inputs.cpp checkpoint_target.cpp)
target_link_libraries(fuzz_replay PRIVATE nasdqn::nasdqn)
add_test(NAME fuzz_regressions COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
add_test(NAME fuzz_seed_write COMMAND fuzz_replay --seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz_seed_corpus COMMAND fuzz_replay ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set_tests_properties(fuzz_seed_write PROPERTIES FIXTURES_SETUP fuzz_seeds)
set_tests_properties(fuzz_seed_corpus PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
set_tests_properties(fuzz_regressions fuzz_seed_write fuzz_seed_corpus PROPERTIES LABELS "unit;fuzz")
