# Installs golem into a fresh prefix, builds tests/package (an application
# outside the tree) against it with find_package(golem CONFIG), and runs
# the application with copies of the domain files: the installed copy
# alone must reproduce the Section 5.2 trace.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DSANITIZER_FLAGS=...] -P package_consumer.cmake
# A sanitized golem needs a sanitized application (SANITIZER_FLAGS).
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
file(COPY ${SOURCE_DIR}/tests/package/ DESTINATION ${WORK_DIR}/app-src)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/app-src -B ${WORK_DIR}/app-build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_FLAGS=${SANITIZER_FLAGS}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the application failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/app-build -j2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the application failed:\n${out}\n${err}")
endif()
file(COPY ${SOURCE_DIR}/domains/blocks/blocks.pl ${SOURCE_DIR}/domains/blocks/paper-5.2.exo
     DESTINATION ${WORK_DIR}/data)
# (an installed golem brings no sanitizer defaults: the application's
# runtime gets them here, those for libswipl from cpp/src/libswipl.tsan)
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=GOLEM_PROLOG_DIR ASAN_OPTIONS=detect_leaks=0
                        TSAN_OPTIONS=suppressions=${SOURCE_DIR}/cpp/src/libswipl.tsan
                        ${WORK_DIR}/app-build/paper_trace_app blocks.pl paper-5.2.exo
                WORKING_DIRECTORY ${WORK_DIR}/data
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the application failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "paper trace reproduced")
  message(FATAL_ERROR "unexpected output:\n${out}")
endif()
