# The nasdqn static library: pure computation, no I/O, no heap after init.
add_library(nasdqn STATIC
  src/adam.cpp
  src/agent_pool.cpp
  src/agent_presets.cpp
  src/agent_table.cpp
  src/arch.cpp
  src/architecture_update.cpp
  src/c_api.cpp
  src/check_rollouts.cpp
  src/checkpoint.cpp
  src/config_fields.cpp
  src/controller.cpp
  src/dmath_exp_log.cpp
  src/dmath_lanes.cpp
  src/dmath_sqrt.cpp
  src/dmath_tanh.cpp
  src/dmath_trig.cpp
  src/distill.cpp
  src/deploy.cpp
  src/dqn.cpp
  src/float_env.cpp
  src/golden.cpp
  src/grow.cpp
  src/grow_update.cpp
  src/hash.cpp
  src/kernels_fast.cpp
  src/kernels_ref.cpp
  src/mcu_profile.cpp
  src/mlp.cpp
  src/plant_acrobot.cpp
  src/plant_cartpole.cpp
  src/plant_external.cpp
  src/plant_mountain_car.cpp
  src/plant_pendulum.cpp
  src/plant_table.cpp
  src/pendulum.cpp
  src/policy.cpp
  src/race.cpp
  src/race_update.cpp
  src/replay.cpp
  src/rng.cpp
  src/search_space.cpp
  src/status.cpp
  src/trainer.cpp
  src/transfer.cpp
)
add_library(nasdqn::nasdqn ALIAS nasdqn)

target_include_directories(nasdqn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(nasdqn PUBLIC cxx_std_17)
set_target_properties(nasdqn PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)

# Determinism and embedded flags, private to the library: the public headers
# hold no float arithmetic, so a user's own flags cannot change our results.
target_compile_options(nasdqn PRIVATE -ffp-contract=off -fno-exceptions -fno-rtti)
target_link_libraries(nasdqn PRIVATE $<BUILD_INTERFACE:nasdqn_warnings>)

# --- install + exported package: find_package(nasdqn) -----------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS nasdqn EXPORT nasdqnTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/nasdqn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT nasdqnTargets NAMESPACE nasdqn::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nasdqn)
configure_package_config_file(cmake/nasdqnConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/nasdqnConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nasdqn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/nasdqnConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/nasdqnConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/nasdqnConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nasdqn)
