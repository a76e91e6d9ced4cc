# Installs nasdqn into a scratch prefix, then builds a tiny user project
# against it twice: once through find_package(nasdqn), once through
# add_subdirectory() of the source tree. Run with cmake -P.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed: ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/lib-build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX} -DNASDQN_BUILD_TESTS=OFF -DNASDQN_BUILD_APPS=OFF
    -DCMAKE_INSTALL_PREFIX=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/lib-build -j 2)
run(${CMAKE_COMMAND} --install ${WORK_DIR}/lib-build)

foreach(mode package subdirectory)
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/user-${mode}
      -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix}
      -DCONSUME_MODE=${mode} -DNASDQN_SOURCE_DIR=${SOURCE_DIR})
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/user-${mode} -j 2)
  run(${WORK_DIR}/user-${mode}/user_app)
endforeach()
message(STATUS "consumer builds ok (package and subdirectory)")
