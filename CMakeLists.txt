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
target_compile_features(CGAL_Relief INTERFACE cxx_std_17)

install(DIRECTORY include/CGAL DESTINATION include)
install(TARGETS CGAL_Relief EXPORT CGAL_ReliefTargets)
install(EXPORT CGAL_ReliefTargets NAMESPACE CGAL:: FILE CGAL_ReliefTargets.cmake DESTINATION lib/cmake/CGAL_Relief)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/CGAL_ReliefConfig.cmake
  "include(CMakeFindDependencyMacro)\nfind_dependency(CGAL)\nfind_dependency(Eigen3)\ninclude(CGAL_Eigen3_support)\ninclude(\${CMAKE_CURRENT_LIST_DIR}/CGAL_ReliefTargets.cmake)\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_ReliefConfig.cmake DESTINATION lib/cmake/CGAL_Relief)

# Synthetic data generator and quality measures, shared by examples, tests and benchmarks.
add_library(Relief_synthetic INTERFACE)
target_include_directories(Relief_synthetic INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/examples/Relief)
target_link_libraries(Relief_synthetic INTERFACE CGAL_Relief)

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
endif()
if(RELIEF_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Relief)
endif()
