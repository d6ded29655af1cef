# Installs golem into a fresh prefix, moves it elsewhere, and runs the
# Section 5.2 trace with the installed binary: the Prolog sources must be
# found beside it, not in the build or source tree.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DSTATE=ON|OFF -P installed_cli.cmake
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/staging
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
file(RENAME ${WORK_DIR}/staging ${WORK_DIR}/moved)
file(COPY ${SOURCE_DIR}/domains/blocks/blocks.pl ${SOURCE_DIR}/domains/blocks/paper-5.2.exo
     DESTINATION ${WORK_DIR}/data)
execute_process(COMMAND ${WORK_DIR}/moved/bin/golem run blocks.pl --exo paper-5.2.exo --trace jsonl
                WORKING_DIRECTORY ${WORK_DIR}/data
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed golem failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "\"plan\":\\[\"moveToTable\\(r2\\)\",\"moveToTable\\(r1\\)\",\"moveToTable\\(a1\\)\"\\]")
  message(FATAL_ERROR "the installed golem did not produce the paper's second recovery:\n${out}")
endif()
if(NOT out MATCHES "\"status\":\"completed\"")
  message(FATAL_ERROR "the installed golem's run did not complete:\n${out}")
endif()

# golem starts from the compiled state installed beside the sources
# (share/golem/golem.prc) while no source is newer than it: a source
# broken, but dated before the state, is never compiled ...  (A
# thread-sanitized build has no state: cpp/CMakeLists.txt says why.)
if(NOT STATE)
  if(EXISTS ${WORK_DIR}/moved/share/golem/golem.prc)
    message(FATAL_ERROR "a build without the compiled state installed one")
  endif()
  return()
endif()
set(source ${WORK_DIR}/moved/share/golem/prolog/golem/explanation.pl)
if(NOT EXISTS ${WORK_DIR}/moved/share/golem/golem.prc)
  message(FATAL_ERROR "the compiled state was not installed")
endif()
file(APPEND ${source} "\nthis is not Prolog (\n")
execute_process(COMMAND touch -d "2000-01-01" ${source})
execute_process(COMMAND ${WORK_DIR}/moved/bin/golem check blocks.pl
                WORKING_DIRECTORY ${WORK_DIR}/data
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR err MATCHES "explanation.pl")
  message(FATAL_ERROR "golem did not start from its compiled state (${rc}): ${err}")
endif()
# ... and once it is newer (edited after the build), the sources are
# compiled, so the edit is what runs: here, a syntax error naming the file,
# which stops golem (exit 2) rather than running without the lost clause.
file(TOUCH ${source})
execute_process(COMMAND ${WORK_DIR}/moved/bin/golem check blocks.pl
                WORKING_DIRECTORY ${WORK_DIR}/data
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT err MATCHES "explanation.pl")
  message(FATAL_ERROR "golem started from a compiled state older than an edited source (${rc}): ${err}")
endif()
if(NOT rc EQUAL 2 OR NOT err MATCHES "golem's Prolog sources under .* did not compile")
  message(FATAL_ERROR "a syntax error in golem's own sources did not stop golem (${rc}): ${err}")
endif()
