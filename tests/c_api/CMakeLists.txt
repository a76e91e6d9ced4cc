# The C interface (lib/include/nasdqn/nasdqn.h) used from a C99 program.
# The library is C++, so the program links through the C++ driver
# (LINKER_LANGUAGE CXX) for the C++ runtime it needs; nothing else differs
# from a firmware written in C.
enable_language(C)
add_executable(test_c_api test_c_api.c)
set_target_properties(test_c_api PROPERTIES
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_link_libraries(test_c_api PRIVATE nasdqn::nasdqn)
target_compile_options(test_c_api PRIVATE -ffp-contract=off
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion $<$<BOOL:${NASDQN_WERROR}>:-Werror>)
add_test(NAME c_api COMMAND test_c_api)
set_tests_properties(c_api PROPERTIES LABELS "unit;c_api")

# Every C entry point against a hostile caller (NULL, undersized and
# misaligned storage, SIZE_MAX sizes, damaged blobs, garbage observations),
# with canary bytes around every buffer. A C++ doctest suite: it reads the
# C++ headers only for reference results (the unchecked forward pass, the
# blob's CRC) and calls the library through nasdqn.h alone.
add_executable(test_c_api_hostile test_c_api_hostile.cpp $<TARGET_OBJECTS:nasdqn_test_main>)
target_link_libraries(test_c_api_hostile PRIVATE nasdqn::nasdqn doctest::doctest nasdqn_test_warnings)
target_compile_options(test_c_api_hostile PRIVATE -ffp-contract=off)
add_test(NAME c_api_hostile COMMAND test_c_api_hostile)
set_tests_properties(c_api_hostile PROPERTIES LABELS "unit;c_api")
