find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Where the public real meshes are expected: ../shared/data/real beside the clone.
get_filename_component(RELIEF_REAL_DATA_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data/real" ABSOLUTE)

# The tool's tests need the tool (RELIEF_BUILD_EXAMPLES).
set(relief_test_names stages extract_relief editing)
if(TARGET relief)
  list(APPEND relief_test_names relief_tool)
endif()
# One target builds them all: the Makefile generator builds the targets named on
# one command line one after another, on one core.
add_custom_target(relief_tests)
foreach(t ${relief_test_names})
  add_executable(test_${t} test_${t}.cpp)
  target_link_libraries(test_${t} PRIVATE Relief_synthetic GTest::gtest_main)
  target_compile_definitions(test_${t} PRIVATE RELIEF_DEFAULT_REAL_DATA="${RELIEF_REAL_DATA_DEFAULT}")
  gtest_discover_tests(test_${t} DISCOVERY_TIMEOUT 60)
  add_dependencies(relief_tests test_${t})
endforeach()
if(TARGET relief)
  add_dependencies(test_relief_tool relief relief_generate)
  target_compile_definitions(test_relief_tool PRIVATE
    RELIEF_TOOL="$<TARGET_FILE:relief>" RELIEF_GENERATE="$<TARGET_FILE:relief_generate>")
endif()

# Seed corpus of the fuzzer (the harness itself needs clang: see RELIEF_BUILD_FUZZER)
add_executable(make_fuzz_corpus fuzz/make_fuzz_corpus.cpp)
target_link_libraries(make_fuzz_corpus PRIVATE Relief_synthetic)

