# The host program `nasdqn`: runs the paper's experiment and writes the report.
# Host code may allocate; the library it drives does not after init.
#
# Everything except main.cpp goes into nasdqn_app_core so the app's tests
# (tests/app/) link the same code the binary runs. Sources are globbed so
# that a new module needs no edit here.
file(GLOB NASDQN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(nasdqn_app_core STATIC ${NASDQN_APP_SOURCES})
target_include_directories(nasdqn_app_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nasdqn_app_core PUBLIC nasdqn::nasdqn nasdqn_host PRIVATE nasdqn_warnings)
target_compile_features(nasdqn_app_core PUBLIC cxx_std_17)
# Host code follows the library's float rules too: no contraction into FMA
# (the peak-FLOP measurement must count separate multiplies and adds, and
# report numbers should not depend on the CPU).
target_compile_options(nasdqn_app_core PUBLIC -ffp-contract=off)

# The stored golden hash, for `nasdqn selftest`.
file(STRINGS ${PROJECT_SOURCE_DIR}/tests/golden/golden_scenario.txt NASDQN_GOLDEN_LINE REGEX "^golden ")
string(REGEX REPLACE "^golden ([0-9a-f]+).*" "\\1" NASDQN_GOLDEN_HASH "${NASDQN_GOLDEN_LINE}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/golden/golden_scenario.txt)
target_compile_definitions(nasdqn_app_core PUBLIC NASDQN_GOLDEN_HASH="${NASDQN_GOLDEN_HASH}")

add_executable(nasdqn_cli main.cpp)
set_target_properties(nasdqn_cli PROPERTIES OUTPUT_NAME nasdqn)
target_link_libraries(nasdqn_cli PRIVATE nasdqn_app_core nasdqn_warnings)
install(TARGETS nasdqn_cli RUNTIME DESTINATION bin)

# A controller loop over an exported policy (README, "Running a policy in a
# controller"): the host twin of a firmware's main loop.
add_executable(nasdqn_controller_example controller_example.cpp)
target_link_libraries(nasdqn_controller_example PRIVATE nasdqn::nasdqn nasdqn_host nasdqn_warnings)
