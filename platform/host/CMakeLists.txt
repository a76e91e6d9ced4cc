# Host platform glue: clock, files, threads, signals, terminal. Never linked
# into lib/.
find_package(Threads REQUIRED)
file(GLOB NASDQN_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nasdqn_host STATIC ${NASDQN_HOST_SOURCES})
target_include_directories(nasdqn_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(nasdqn_host PUBLIC Threads::Threads PRIVATE nasdqn_warnings)
target_compile_features(nasdqn_host PUBLIC cxx_std_17)
