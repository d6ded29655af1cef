cmake_minimum_required(VERSION 3.25)
project(golem
        VERSION 0.1.0
        DESCRIPTION "Golog programs on-line under an execution monitor (De Giacomo, Reiter & Soutchanski, KR'98)"
        LANGUAGES CXX)

# SWI-Prolog 9.0.4's SWI-cpp2.h does not compile as C++20.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# Binaries in bin/, libraries in lib/, Prolog sources in share/golem/prolog:
# the same layout as an installation, so the runtime finds its sources the
# same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/golem)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/prolog ${PROJECT_BINARY_DIR}/share/golem/prolog SYMBOLIC)

option(GOLEM_BUILD_TESTS "Build golem's tests" ON)
option(GOLEM_BUILD_EXAMPLES "Build the numbered examples" ON)
option(GOLEM_SHARED "Build libgolem as a shared library (it finds its Prolog sources relative to itself)" ON)
option(GOLEM_FUZZ "Build the libFuzzer targets (needs clang; see docs/robustness.md)" OFF)
set(GOLEM_SANITIZE "" CACHE STRING "Build with sanitizers: address (ASan + UBSan) or thread (TSan)")
set_property(CACHE GOLEM_SANITIZE PROPERTY STRINGS "" address thread)

find_package(SWIPL 9 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(GOLEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GOLEM_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DGOLEM_FUZZ=ON ...")
  endif()
  # Everything is instrumented for coverage; the targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(GOLEM_SANITIZE STREQUAL "")
    set(GOLEM_SANITIZE address)
  endif()
endif()
if(GOLEM_SANITIZE STREQUAL "address")
  # Its runtime options live in cpp/src/sanitizer_options.cpp.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(GOLEM_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT GOLEM_SANITIZE STREQUAL "")
  message(FATAL_ERROR "GOLEM_SANITIZE must be empty, address or thread, not '${GOLEM_SANITIZE}'")
endif()

# Gives every test added so far in the calling directory the timeout
# GOLEM_TEST_TIMEOUT.
function(golem_test_timeouts)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(tests)
    set_tests_properties(${tests} PROPERTIES TIMEOUT ${GOLEM_TEST_TIMEOUT})
  endif()
endfunction()

# Our own code builds without warnings.
function(golem_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  if(GOLEM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's flow analysis gives false maybe-uninitialized warnings in
    # libstdc++ (std::function inside std::regex) under sanitizers.
    target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
  endif()
endfunction()

# Installed binaries find libgolem in ../lib.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_subdirectory(cpp)

if(GOLEM_BUILD_TESTS)
  enable_testing()
  # A test that hangs fails, naming itself, instead of holding a CI run
  # until the run's own limit.  The longest tests take about 20 s, and
  # about a minute under ThreadSanitizer.
  set(GOLEM_TEST_TIMEOUT 300)
  add_subdirectory(tests)
endif()
if(GOLEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(GOLEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The CMake package: find_package(golem CONFIG) and golem::golem.
include(CMakePackageConfigHelpers)
configure_package_config_file(cpp/cmake/golemConfig.cmake.in ${PROJECT_BINARY_DIR}/golemConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/golem)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/golemConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/golemConfig.cmake ${PROJECT_BINARY_DIR}/golemConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/golem)
install(EXPORT golemTargets NAMESPACE golem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/golem)
