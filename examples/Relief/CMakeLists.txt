# The relief tool
add_executable(relief tool/relief.cpp)
target_link_libraries(relief PRIVATE ${RELIEF_LIBRARY})

# Synthetic data with ground truth
add_executable(relief_generate relief_generate.cpp)
target_link_libraries(relief_generate PRIVATE Relief_synthetic)

# Both programs of the quick start in one target, built in parallel (the
# Makefile generator builds targets named on one command line one at a time)
add_custom_target(relief_programs)
add_dependencies(relief_programs relief relief_generate)

# One small program per public function
foreach(example extract_relief smooth_normals reconstruct_base_surface fill_base_surface
                compute_relief_heights segment_relief edit_relief relief_editor)
  add_executable(${example}_example ${example}_example.cpp)
  target_link_libraries(${example}_example PRIVATE Relief_synthetic)
endforeach()
