# cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DWORK_DIR=… [-DCXX_FLAGS=…] -P TestPackage.cmake
# (CXX_FLAGS: the flags the libraries were built with, e.g. the sanitizers of the asan preset)
# Installs the build tree into a fresh prefix, then configures, builds and runs
# tests/package_consumer against it with find_package(hatch).
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE r OUTPUT_QUIET)
if(r)
  message(FATAL_ERROR "install failed: ${r}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/package_consumer
                        -B ${WORK_DIR}/build -G Ninja -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                        "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" 
                RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer configure failed: ${r}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer build failed: ${r}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer run failed: ${r}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/render_consumer ${WORK_DIR} RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "render consumer run failed: ${r}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/form_consumer RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "form consumer run failed: ${r}")
endif()
