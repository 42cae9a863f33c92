# Finds the Debian 12 packages Shaker builds on. Every failure names the package to install, so a
# missing dependency never surfaces as a raw compiler error.

function(shaker_require found debian_package what)
  if(NOT ${found})
    message(FATAL_ERROR
      "Shaker needs ${what}: install the Debian package '${debian_package}' "
      "(scripts/install-deps.sh installs everything).")
  endif()
endfunction()

find_package(glm CONFIG QUIET)
shaker_require(glm_FOUND libglm-dev "GLM")

find_package(Eigen3 3.3 CONFIG QUIET)
shaker_require(Eigen3_FOUND libeigen3-dev "Eigen 3")

find_package(Threads REQUIRED)

if(SHAKER_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(NOT GTest_FOUND)
    find_package(GTest QUIET)
  endif()
  shaker_require(GTest_FOUND libgtest-dev "GoogleTest")
endif()

if(SHAKER_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  shaker_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()

# clang-only targets (libFuzzer) are built when clang++ is present and skipped otherwise.
find_program(SHAKER_CLANGXX NAMES clang++ clang++-14)
if(SHAKER_CLANGXX)
  message(STATUS "Shaker: clang++ found (${SHAKER_CLANGXX}); fuzzers will be built")
else()
  message(STATUS "Shaker: clang++ not found; fuzzers skipped (install 'clang')")
endif()
