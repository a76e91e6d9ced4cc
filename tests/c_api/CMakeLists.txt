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
set_tests_properties(c_api PROPERTIES LABELS "unit")
