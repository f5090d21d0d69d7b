cmake_minimum_required(VERSION 3.16)
project(CGAL_Relief VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RELIEF_BUILD_EXAMPLES "Build the examples and the relief tool" ON)
option(RELIEF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RELIEF_BUILD_BENCHMARKS "Build the benchmarks and the evaluation program" ON)
option(RELIEF_BUILD_FUZZER "Build the libFuzzer harness (needs clang)" OFF)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "CGAL Relief needs Eigen 3 (libeigen3-dev)")
endif()

# The header-only library: link CGAL::Relief to get the include path and its dependencies.
add_library(CGAL_Relief INTERFACE)
add_library(CGAL::Relief ALIAS CGAL_Relief)
target_include_directories(CGAL_Relief INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_Relief INTERFACE CGAL::CGAL CGAL::Eigen3_support)
# TBB (libtbb-dev) runs the per-vertex loops of the editing steps in parallel; optional
option(RELIEF_USE_TBB "Use TBB where it serves (libtbb-dev)" ON)
if(RELIEF_USE_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(CGAL_Relief INTERFACE CGAL::TBB_support)
  else()
    message(STATUS "TBB not found: the editing steps run on one core")
  endif()
endif()
# CHOLMOD (libsuitesparse-dev) factors the large systems of the extraction; optional,
# Eigen's SimplicialLDLT otherwise. With OpenBLAS (libopenblas0-pthread) its supernodal
# blocks run on every core.
option(RELIEF_USE_CHOLMOD "Use CHOLMOD for the sparse factorizations (libsuitesparse-dev)" ON)
if(RELIEF_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "CHOLMOD: ${CHOLMOD_LIBRARY}")
    target_include_directories(CGAL_Relief INTERFACE ${CHOLMOD_INCLUDE_DIR})
    # dlsym finds the OpenMP runtime that CHOLMOD brings (see linear_systems.h)
    target_link_libraries(CGAL_Relief INTERFACE ${CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS})
    target_compile_definitions(CGAL_Relief INTERFACE CGAL_RELIEF_USE_CHOLMOD)
  else()
    message(STATUS "CHOLMOD not found: the factorizations use Eigen's SimplicialLDLT")
  endif()
endif()
target_compile_features(CGAL_Relief INTERFACE cxx_std_17)

install(DIRECTORY include/CGAL DESTINATION include)
install(TARGETS CGAL_Relief EXPORT CGAL_ReliefTargets)
install(EXPORT CGAL_ReliefTargets NAMESPACE CGAL:: FILE CGAL_ReliefTargets.cmake DESTINATION lib/cmake/CGAL_Relief)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/CGAL_ReliefConfig.cmake
  "include(CMakeFindDependencyMacro)\nfind_dependency(CGAL)\nfind_dependency(Eigen3)\ninclude(CGAL_Eigen3_support)\ninclude(\${CMAKE_CURRENT_LIST_DIR}/CGAL_ReliefTargets.cmake)\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_ReliefConfig.cmake DESTINATION lib/cmake/CGAL_Relief)

# The extraction pipeline compiled once for the project's own programs: each
# program that extracts instantiated it before, about half of its compile time.
# The library stays header-only (this target is not installed).
option(RELIEF_SEPARATE_EXTRACTION_CORE "Compile the extraction pipeline once for the tests, examples and benchmarks" ON)
if(RELIEF_SEPARATE_EXTRACTION_CORE)
  add_library(CGAL_Relief_extraction_core STATIC src/Relief/extraction_core.cpp)
  add_library(CGAL::Relief_extraction_core ALIAS CGAL_Relief_extraction_core)
  target_link_libraries(CGAL_Relief_extraction_core PUBLIC CGAL_Relief)
  target_compile_definitions(CGAL_Relief_extraction_core PUBLIC CGAL_RELIEF_SEPARATE_EXTRACTION_CORE)
  set(RELIEF_LIBRARY CGAL_Relief_extraction_core)
else()
  set(RELIEF_LIBRARY CGAL_Relief)
endif()

# Synthetic data generator and quality measures, shared by examples, tests and
# benchmarks; the generator is compiled once (needing CGAL only, it builds beside
# the extraction core, not after it).
add_library(Relief_synthetic_generator STATIC examples/Relief/synthetic/synthetic_relief.cpp)
target_include_directories(Relief_synthetic_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/examples/Relief)
target_link_libraries(Relief_synthetic_generator PUBLIC CGAL::CGAL)
add_library(Relief_synthetic INTERFACE)
target_link_libraries(Relief_synthetic INTERFACE Relief_synthetic_generator ${RELIEF_LIBRARY})

if(RELIEF_BUILD_EXAMPLES)
  add_subdirectory(examples/Relief)
endif()
if(RELIEF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Relief)
endif()
if(RELIEF_BUILD_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RELIEF_BUILD_FUZZER needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_executable(fuzz_read_extract test/Relief/fuzz/fuzz_read_extract.cpp)
  target_link_libraries(fuzz_read_extract PRIVATE CGAL_Relief)
  target_compile_options(fuzz_read_extract PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_read_extract PRIVATE -fsanitize=fuzzer,address,undefined)
  # the harness and its seed corpus's program, built in parallel
  add_custom_target(fuzz_programs)
  add_dependencies(fuzz_programs fuzz_read_extract)
  if(TARGET make_fuzz_corpus)
    add_dependencies(fuzz_programs make_fuzz_corpus)
  endif()
endif()
if(RELIEF_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Relief)
endif()
