cmake_minimum_required(VERSION 3.25)
project(uwx VERSION 0.1.0 LANGUAGES C CXX)

# uwx — smoothed particle hydrodynamics for underwater explosions.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(UWX_WERROR "Treat compiler warnings as errors" OFF)
# -march=native: the build machine's vector instructions. Switch it off (-DUWX_NATIVE=OFF) for a
# binary that runs on other CPUs: an install on a cluster whose login node is not its compute
# nodes, a package, a container (docs/performance.md "Building for another machine").
option(UWX_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(UWX_BUILD_TESTS "Build the test suite" ON)
option(UWX_BUILD_BENCH "Build the benchmarks under tests/bench" ON)
# libFuzzer targets for the input readers (tests/fuzz, scripts/fuzz): clang only; everything built
# here (uwx_core, uwx_decomp, the executables) gets coverage instrumentation, ASan and UBSan.
option(UWX_FUZZ "Build the libFuzzer targets under tests/fuzz (clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-add contraction: the same expression gives the same bits wherever it is
# inlined, which the bitwise rank-count and restart guarantees rely on.
add_compile_options(-ffp-contract=off)
# errno is not read after a math call; without it std::sqrt is one instruction, and a loop of
# them vectorises (kernel/kernel_batch.hpp). The results are the same bits.
add_compile_options(-fno-math-errno)
if(UWX_WERROR)
  add_compile_options(-Werror)
endif()
if(UWX_NATIVE)
  add_compile_options(-march=native)
endif()

if(UWX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "UWX_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (Debian: clang libclang-rt-14-dev)")
  endif()
  # The fuzz targets link -fsanitize=fuzzer (tests/fuzz); the code under test is instrumented for
  # coverage and checked by ASan and UBSan (every UBSan finding is fatal).
  set(UWX_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(-fsanitize=fuzzer-no-link ${UWX_SANITIZE})
  add_link_options(${UWX_SANITIZE})
endif()

# The checked build of `scripts/test --sanitize` (docs/reliability.md): AddressSanitizer with its
# leak checker, UndefinedBehaviorSanitizer (every finding fatal) and libstdc++'s bounds assertions.
option(UWX_SANITIZERS "Build with ASan, UBSan and _GLIBCXX_ASSERTIONS (scripts/test --sanitize)" OFF)
if(UWX_SANITIZERS)
  set(UWX_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                          -fno-omit-frame-pointer)
  # GCC's -Wmaybe-uninitialized misfires on the instrumented code (a loop counter in
  # diag/bubble.hpp); the default build keeps the warning, as an error.
  add_compile_options(${UWX_SANITIZER_FLAGS} -Wno-maybe-uninitialized)
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
  add_link_options(${UWX_SANITIZER_FLAGS})
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "uwx needs parallel HDF5 (Debian: libhdf5-openmpi-dev); found a serial HDF5 at ${HDF5_INCLUDE_DIRS}")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# Threads inside a rank: the pair loops (stage/stage_core.hpp for_each_owned), OMP_NUM_THREADS.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Git QUIET)

add_subdirectory(decomp)
add_subdirectory(lib)
add_subdirectory(app)

# cmake --install: the executables, the Python tools (plots, tables) and the example inputs.
include(GNUInstallDirs)
install(DIRECTORY tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uwx/tools
        FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                         WORLD_READ WORLD_EXECUTE)
install(DIRECTORY inputs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uwx/inputs)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(UWX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(UWX_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
