cmake_minimum_required(VERSION 3.20)
project(turbid VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -DNDEBUG")
option(TURBID_WERROR "Treat warnings as errors" ON)
add_compile_options(-Wall -Wextra)
# sqrt, exp and friends never report through errno here, and nothing reads the floating-point
# exception flags: without errno they vectorise, and without trapping math GCC may evaluate both
# sides of a select (a clamp in a loop) and vectorise it. Neither changes any result.
add_compile_options(-fno-math-errno -fno-trapping-math)
# 256-bit vectors where the CPU has 512-bit ones: on this project's machine (AMD EPYC, AVX-512)
# the scalar transport sweep runs 22 % and the flow step 6-14 % faster than with GCC's 512-bit
# default for -march=native (bench/RESULTS.md); the DEM is unchanged.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mprefer-vector-width=256 TURBID_HAS_PREFER_VECTOR_WIDTH)
if(TURBID_HAS_PREFER_VECTOR_WIDTH)
  add_compile_options(-mprefer-vector-width=256)
endif()
if(TURBID_WERROR)
  add_compile_options(-Werror)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# Every source file of the solver goes into one static library; the CLI, the tests and the
# benchmarks link against it.
file(GLOB_RECURSE TURBID_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER TURBID_SOURCES EXCLUDE REGEX "src/app/main.cpp$")
add_library(turbid_lib STATIC ${TURBID_SOURCES})
target_include_directories(turbid_lib PUBLIC src)
# toml++ is compiled once (src/core/toml_impl.cpp), not in every translation unit.
target_compile_definitions(turbid_lib PUBLIC TOML_HEADER_ONLY=0 TURBID_VERSION="${PROJECT_VERSION}"
  TURBID_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(turbid_lib PUBLIC MPI::MPI_CXX PkgConfig::FFTW3 tomlplusplus::tomlplusplus)

# The source revision at configure time, for summary.json and run.log ("unknown" outside git).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE TURBID_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TURBID_GIT_REVISION)
  set(TURBID_GIT_REVISION unknown)
endif()
set_source_files_properties(src/app/run_case.cpp PROPERTIES COMPILE_DEFINITIONS TURBID_GIT_REVISION="${TURBID_GIT_REVISION}")

add_executable(turbid src/app/main.cpp)
target_link_libraries(turbid PRIVATE turbid_lib CLI11::CLI11)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
