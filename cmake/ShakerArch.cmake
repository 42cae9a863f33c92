# The instruction set the engine is compiled for. The IK solver, the constraint engine and the
# clip evaluator are short-vector floating-point code (Jacobian rows of a few dozen doubles, 3×3
# and quaternion algebra): AVX2 with FMA makes the whole-body IK solve ~15% faster than the
# baseline x86-64 build. It is used only when the build machine itself runs it (checked at
# configure time), so a build on an older CPU still works; -DSHAKER_ARCH= forces the baseline.
# Floating-point contraction stays off: a fused multiply-add rounds once where the source rounds
# twice, which breaks exact identities the clip language keeps (a blend at weight 0 or 1
# reproduces its operand bit for bit). A build is bit-deterministic; builds for different
# instruction sets may still differ in the last bits (Eigen's vectorised reductions).
include(CheckCXXSourceRuns)

if(NOT DEFINED SHAKER_ARCH)
  set(_shaker_arch "")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    set(CMAKE_REQUIRED_QUIET ON)
    check_cxx_source_runs([=[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                       __builtin_cpu_supports("bmi2")
                   ? 0
                   : 1;
      }]=] SHAKER_CPU_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    unset(CMAKE_REQUIRED_QUIET)
    if(SHAKER_CPU_RUNS_X86_64_V3)
      set(_shaker_arch "x86-64-v3")
    endif()
  endif()
  set(SHAKER_ARCH "${_shaker_arch}" CACHE STRING
      "-march value for the engine (empty: the compiler's default)")
endif()

if(SHAKER_ARCH)
  add_compile_options(-march=${SHAKER_ARCH} -ffp-contract=off)
  message(STATUS "Shaker: compiling for -march=${SHAKER_ARCH}")
else()
  message(STATUS "Shaker: compiling for the compiler's default instruction set")
endif()
