# A stand-in for doctest's package config in cross builds. doctest is one
# header; the host package installs it as /usr/include/doctest/doctest.h, and
# adding /usr/include to a cross compiler's include path would let the host's
# libc headers shadow the target sysroot's. This config copies the header
# into the build tree and exposes only that directory.
#   -DNASDQN_DOCTEST_HEADER=/path/to/doctest.h   another copy of the header
if(TARGET doctest::doctest)
  set(doctest_FOUND TRUE)
  return()
endif()
if(NOT NASDQN_DOCTEST_HEADER)
  find_file(NASDQN_DOCTEST_HEADER doctest.h PATHS /usr/include/doctest /usr/local/include/doctest
            NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
endif()
if(NOT NASDQN_DOCTEST_HEADER OR NOT EXISTS "${NASDQN_DOCTEST_HEADER}")
  set(doctest_FOUND FALSE)
  set(doctest_NOT_FOUND_MESSAGE "doctest.h not found (install doctest-dev or set NASDQN_DOCTEST_HEADER)")
  return()
endif()
set(_nasdqn_doctest_include ${CMAKE_BINARY_DIR}/doctest-include)
configure_file(${NASDQN_DOCTEST_HEADER} ${_nasdqn_doctest_include}/doctest/doctest.h COPYONLY)
add_library(doctest::doctest INTERFACE IMPORTED)
set_target_properties(doctest::doctest PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${_nasdqn_doctest_include})
set(doctest_FOUND TRUE)
