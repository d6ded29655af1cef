# The golem library (runtime, facade, traces) and the golem CLI.
if(GOLEM_SHARED)
  set(golem_library_type SHARED)
else()
  set(golem_library_type STATIC)
endif()
add_library(golem ${golem_library_type}
  src/adversary.cpp
  src/build.cpp
  src/diagnostics.cpp
  src/domain.cpp
  src/error.cpp
  src/exogenous.cpp
  src/heap.cpp
  src/monitor.cpp
  src/native/check_memo.cpp
  src/native/search.cpp
  src/native/store.cpp
  src/observed_fluents.cpp
  src/input_files.cpp
  src/options_json.cpp
  src/program.cpp
  src/prolog.cpp
  src/runtime.cpp
  src/situation.cpp
  src/step.cpp
  src/action.cpp
  src/term.cpp
  src/trace.cpp
  src/verifier.cpp)
add_library(golem::golem ALIAS golem)
if(GOLEM_SANITIZE STREQUAL "address" OR GOLEM_SANITIZE STREQUAL "thread")
  # The sanitizer runtime looks for its default options in the executable:
  # every executable of the build that links golem gets them.
  target_sources(golem INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/sanitizer_options.cpp>)
endif()
if(GOLEM_SANITIZE STREQUAL "thread")
  target_compile_definitions(golem INTERFACE
    $<BUILD_INTERFACE:GOLEM_TSAN_SUPPRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/src/libswipl.tsan">)
endif()
target_include_directories(golem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(golem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(golem
  PUBLIC Threads::Threads
  PRIVATE swipl::libswipl nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# What an application needs comes with golem::golem: C++17 (the headers
# use std::optional and std::filesystem) and threads (sources and
# observers may run on the application's threads).
target_compile_features(golem PUBLIC cxx_std_17)
target_compile_definitions(golem PRIVATE
  GOLEM_SWIPL_ARGV0="${SWIPL_EXECUTABLE}"
  GOLEM_INSTALL_PROLOG_DIR="${CMAKE_INSTALL_FULL_DATADIR}/golem/prolog")
set_target_properties(golem PROPERTIES POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
golem_strict_warnings(golem)

# golem's Prolog sources compiled into a SWI-Prolog saved state
# (share/golem/golem.prc), which the runtime starts from instead of
# compiling the sources at every start (issue 13; see runtime.cpp for when
# it does not).  Rebuilt whenever a source changes.  autoload(false):
# library predicates are autoloaded on first use, as when the sources are
# compiled (a state that resolved them while saving would turn autoloading
# off, and domains that call member/2 unimported would fail).
#
# Not under ThreadSanitizer: restored from a state, SWI-Prolog's collector
# thread frees atoms the state brought while other threads look atoms up,
# and with libswipl not instrumented TSan reports that as races between
# two libswipl frames; ignoring libswipl's calls would hide its locks too,
# and report golem's nodes freed through Prolog's atom collector instead.
# A thread-sanitized golem compiles its sources, as before the state.
if(GOLEM_SANITIZE STREQUAL "thread")
  set(GOLEM_PROLOG_STATE OFF)
else()
  set(GOLEM_PROLOG_STATE ON)
endif()
set(GOLEM_PROLOG_STATE ${GOLEM_PROLOG_STATE} PARENT_SCOPE)
if(GOLEM_PROLOG_STATE)
  file(GLOB_RECURSE golem_prolog_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/prolog/*.pl)
  set(golem_prolog_state ${PROJECT_BINARY_DIR}/share/golem/golem.prc)
  # statistics(errors, 0): a source that printed an error fails the build
  # instead of saving a state without the clauses it lost.
  add_custom_command(OUTPUT ${golem_prolog_state}
    COMMAND ${SWIPL_EXECUTABLE} -q --no-packs -f none
            -g "use_module('${PROJECT_SOURCE_DIR}/prolog/golem/embedding.pl'), statistics(errors, 0), qsave_program('${golem_prolog_state}', [stand_alone(false), foreign(no_save), autoload(false), goal(true), toplevel(halt)])"
            -t halt
    DEPENDS ${golem_prolog_sources}
    COMMENT "Saving golem's Prolog sources as a compiled state"
    VERBATIM)
  add_custom_target(golem_prolog_state ALL DEPENDS ${golem_prolog_state})
  add_dependencies(golem golem_prolog_state)
  install(FILES ${golem_prolog_state} DESTINATION ${CMAKE_INSTALL_DATADIR}/golem)
endif()

# Internal: the library's private helpers (calling the embedding, the
# options' JSON form) for the CLI, the tests and golem-bench, which are
# built with it.  Not installed.
add_library(golem_internal INTERFACE)
target_include_directories(golem_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(golem_internal INTERFACE golem swipl::libswipl nlohmann_json::nlohmann_json)

# The report page is compiled in, so that golem report needs no files at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_page.html GOLEM_REPORT_PAGE)
configure_file(cli/report_page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report_page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cli/report_page.html)
add_executable(golem-cli cli/main.cpp cli/commands.cpp cli/interrupt.cpp cli/serve.cpp cli/trace_file.cpp
                         cli/report.cpp cli/verify.cpp)
target_include_directories(golem-cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_target_properties(golem-cli PROPERTIES OUTPUT_NAME golem)
target_link_libraries(golem-cli PRIVATE golem::golem golem_internal CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
golem_strict_warnings(golem-cli)

install(TARGETS golem EXPORT golemTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/golem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS golem-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/prolog/ DESTINATION ${CMAKE_INSTALL_DATADIR}/golem/prolog)
