cmake_minimum_required(VERSION 3.25)
project(pdamp VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Particle-damper simulator: DEM-FEM coupling for vibrating structures")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PDAMP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PDAMP_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(PDAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PDAMP_FUZZ "Also build libFuzzer binaries of the fuzz targets (clang only; instruments the whole build with ASan and UBSan)" OFF)
option(PDAMP_NATIVE "Optimise for this machine's processor (-march=native); OFF for a portable build" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)

add_library(pdamp_warnings INTERFACE)
target_compile_options(pdamp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wno-missing-field-initializers)
if(PDAMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PDAMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PDAMP_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  # Coverage instrumentation for libFuzzer everywhere; the fuzzer's main is linked only into the
  # libFuzzer binaries (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Version and source revision, baked in for --version and the run manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE PDAMP_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT PDAMP_GIT_COMMIT)
  set(PDAMP_GIT_COMMIT "unknown")
endif()
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/pdamp/version.hpp @ONLY)

# One static library per module, dependencies pointing down only:
#   core <- config <- {dem, fem} <- coupling <- study <- io <- apps
# Each module sees only its own headers and those of the modules below it: its include root is a
# staged folder, build/include/<module>/pdamp/<module> -> src/pdamp/<module>, and it gets the
# staged folders of its dependencies only, so an include that points up fails to compile.
# `pdamp` is the aggregate the program, tests and benchmarks link. Sources are globbed per module
# folder, recursively.
set(PDAMP_MODULES core config dem fem coupling study io)
set(PDAMP_DEPS_core "")
set(PDAMP_DEPS_config core)
set(PDAMP_DEPS_dem config)
set(PDAMP_DEPS_fem config)
set(PDAMP_DEPS_coupling dem fem)
set(PDAMP_DEPS_study coupling)
set(PDAMP_DEPS_io study)
foreach(module ${PDAMP_MODULES})
  set(stage ${CMAKE_BINARY_DIR}/include/${module})
  file(MAKE_DIRECTORY ${stage}/pdamp)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/pdamp/${module} ${stage}/pdamp/${module} SYMBOLIC)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/pdamp/${module}/*.cpp)
  add_library(pdamp_${module} STATIC ${sources})
  target_include_directories(pdamp_${module} PUBLIC ${stage})
  target_link_libraries(pdamp_${module} PRIVATE pdamp_warnings)
  foreach(dep ${PDAMP_DEPS_${module}})
    target_link_libraries(pdamp_${module} PUBLIC pdamp_${dep})
  endforeach()
endforeach()
target_include_directories(pdamp_core PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_include_directories(pdamp_fem PUBLIC ${SPECTRA_INCLUDE_DIR})
target_link_libraries(pdamp_core PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus fmt::fmt Threads::Threads)
target_compile_definitions(pdamp_core PUBLIC PDAMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_library(pdamp INTERFACE)
target_link_libraries(pdamp INTERFACE pdamp_io)
# sqrt without the errno path (nothing reads errno): an inline instruction, which the contact
# batch's loop needs to be vectorised.
target_compile_options(pdamp_core PUBLIC -fno-math-errno)
# The contact and step loops are written to vectorise; with the processor's full vector width
# (AVX2, AVX-512) a step is about twice as fast as with the portable x86-64 baseline (SSE2).
# Results are bitwise repeatable on one build and machine, not across these options.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native PDAMP_HAS_MARCH_NATIVE)
if(PDAMP_NATIVE AND PDAMP_HAS_MARCH_NATIVE)
  target_compile_options(pdamp_core PUBLIC -march=native)
  # GCC 12's own AVX-512 intrinsic headers trip its -Wmaybe-uninitialized (GCC bug 105593, fixed
  # in 13) wherever Eigen's AVX-512 code is inlined: hundreds of false warnings about the
  # compiler's headers, so that one warning is off for AVX-512 builds with GCC 12 (-Wuninitialized,
  # for values that are certainly uninitialised, stays on).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(pdamp_core PUBLIC -Wno-maybe-uninitialized)
  endif()
endif()

# MPI (optional): `mpirun -n K pdamp run` spreads the points over ranks. On by default when an
# MPI is found; without it the program runs in one process (threads, shards).
option(PDAMP_MPI "Build the program with MPI when an MPI is found" ON)
if(PDAMP_MPI)
  # An MPI launcher without its development files (openmpi-bin without libopenmpi-dev) would make
  # FindMPI fail the configuration: look for mpi.h where the wrapper says it is first.
  find_program(PDAMP_MPICXX NAMES mpicxx mpic++)
  set(PDAMP_MPI_USABLE ON)
  if(PDAMP_MPICXX)
    execute_process(COMMAND ${PDAMP_MPICXX} --showme:incdirs OUTPUT_VARIABLE mpi_incdirs
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE mpi_showme)
    if(mpi_showme EQUAL 0)
      separate_arguments(mpi_incdirs)
      find_file(PDAMP_MPI_H mpi.h PATHS ${mpi_incdirs} NO_DEFAULT_PATH)
      if(NOT PDAMP_MPI_H)
        set(PDAMP_MPI_USABLE OFF)
      endif()
    endif()
  endif()
  if(PDAMP_MPI_USABLE)
    find_package(MPI COMPONENTS CXX QUIET)
  endif()
endif()

file(GLOB PDAMP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/pdamp/*.cpp)
add_executable(pdamp_cli ${PDAMP_APP_SOURCES})
set_target_properties(pdamp_cli PROPERTIES OUTPUT_NAME pdamp RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(pdamp_cli PRIVATE pdamp CLI11::CLI11 pdamp_warnings)
if(PDAMP_MPI AND MPI_CXX_FOUND)
  target_link_libraries(pdamp_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(pdamp_cli PRIVATE PDAMP_HAVE_MPI=1)
  message(STATUS "pdamp: MPI ${MPI_CXX_VERSION} found, `mpirun -n K pdamp run` enabled")
else()
  message(STATUS "pdamp: built without MPI (one process: threads and --shard)")
endif()

# The contact-parity driver of the LIGGGHTS comparison (bench/liggghts/physics.py), a plain program
# in every build.
add_executable(bed_physics ${CMAKE_SOURCE_DIR}/bench/liggghts/bed_physics.cpp)
set_target_properties(bed_physics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(bed_physics PRIVATE pdamp pdamp_warnings)

if(PDAMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets with their mutation driver (and ctests), and libFuzzer binaries with PDAMP_FUZZ.
if(PDAMP_BUILD_TESTS OR PDAMP_FUZZ)
  add_subdirectory(fuzz)
endif()
if(PDAMP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
