cmake_minimum_required(VERSION 3.25)
project(stride VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Plugin framework for composable whole-body tasks on humanoid robots")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STRIDE_NATIVE "Compile for the build machine's CPU (-march=native); results are not portable" OFF)
option(STRIDE_BUILD_TESTS "Build the tests" ON)
option(STRIDE_BUILD_BENCHMARKS "Build the benchmarks" ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# Installed programs find the framework libraries next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Warnings and optimisation flags for every target of ours (not for third-party code).
# AddressSanitizer + UndefinedBehaviorSanitizer on everything this build compiles (`./stride test --sanitize`,
# its own build folder; docs/reliability.md). Debian's GCC runtimes (libasan8, libubsan1).
option(STRIDE_SANITIZE "Build with -fsanitize=address,undefined (a test build, not for timing)" OFF)
if(STRIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's flow analysis under the sanitizers' instrumentation reports uninitialised reads inside
  # libstdc++'s <regex> (std::function moves) that the normal build does not: -Wmaybe-uninitialized
  # is off in this build only; the sanitizers check those reads at run time instead.
  add_compile_options(-Wno-maybe-uninitialized)
endif()

# libFuzzer targets (`./stride fuzz`, its own build folder; tests/fuzz, docs/reliability.md): clang only. Every
# library the targets link is compiled with the fuzzer's coverage instrumentation and ASan + UBSan; only the
# targets themselves link libFuzzer's main.
option(STRIDE_FUZZ "Build only the input readers and their libFuzzer targets (clang; a test build)" OFF)
if(STRIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STRIDE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(STRIDE_SANITIZE)
    message(FATAL_ERROR "STRIDE_FUZZ brings its own sanitizers; do not combine it with STRIDE_SANITIZE")
  endif()
  # -O1 and line tables only: fast enough to fuzz, quick to build, stack traces with file:line.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(stride_compile_options INTERFACE)
target_compile_options(stride_compile_options INTERFACE -Wall -Wextra -Wpedantic)
if(STRIDE_NATIVE)
  target_compile_options(stride_compile_options INTERFACE -march=native)
endif()
install(TARGETS stride_compile_options EXPORT strideTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(StrideAddPlugin)

if(STRIDE_FUZZ)
  # The readers and what they need, nothing else: the rest of those folders is built only when a fuzz
  # target depends on it (no tools, plugins, engines or GoogleTest suites).
  add_subdirectory(framework EXCLUDE_FROM_ALL)
  add_subdirectory(sim/host EXCLUDE_FROM_ALL)
  add_subdirectory(sim/live EXCLUDE_FROM_ALL)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(sim)

if(STRIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- SDK: find_package(stride) from an install prefix ------------------------------------------
include(CMakePackageConfigHelpers)
install(EXPORT strideTargets NAMESPACE stride:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
configure_package_config_file(cmake/strideConfig.cmake.in ${PROJECT_BINARY_DIR}/strideConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/strideConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/strideConfig.cmake ${PROJECT_BINARY_DIR}/strideConfigVersion.cmake
  cmake/StrideAddPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
# The robots and the shipped hierarchies, side by side as in the source tree (the hierarchies name the
# robot as ../robots/...); the package gives their directories (STRIDE_ROBOTS_DIR, STRIDE_CONFIGS_DIR).
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stride/robots)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stride/configs)
