// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// X-macro list of the package's named parameters: (tag type, tag value, function).
// No include guard: included several times with different definitions of the macro.

CGAL_RELIEF_NAMED_PARAMETER(smoothing_scale_t, smoothing_scale, smoothing_scale)
CGAL_RELIEF_NAMED_PARAMETER(reliable_normal_cosine_t, reliable_normal_cosine, reliable_normal_cosine)
CGAL_RELIEF_NAMED_PARAMETER(reliable_erosion_rings_t, reliable_erosion_rings, reliable_erosion_rings)
CGAL_RELIEF_NAMED_PARAMETER(reliable_vertex_map_t, reliable_vertex_map, reliable_vertex_map)
CGAL_RELIEF_NAMED_PARAMETER(unreliable_vertex_map_t, unreliable_vertex_map, unreliable_vertex_map)
CGAL_RELIEF_NAMED_PARAMETER(fixed_vertex_map_t, fixed_vertex_map, fixed_vertex_map)
CGAL_RELIEF_NAMED_PARAMETER(height_threshold_t, height_threshold, height_threshold)
CGAL_RELIEF_NAMED_PARAMETER(relief_orientation_t, relief_orientation, relief_orientation)
CGAL_RELIEF_NAMED_PARAMETER(refinement_iterations_t, refinement_iterations, refinement_iterations)
CGAL_RELIEF_NAMED_PARAMETER(region_dilation_rings_t, region_dilation_rings, region_dilation_rings)
CGAL_RELIEF_NAMED_PARAMETER(base_point_map_t, base_point_map, base_point_map)
CGAL_RELIEF_NAMED_PARAMETER(height_map_t, height_map, height_map)
CGAL_RELIEF_NAMED_PARAMETER(is_relief_map_t, is_relief_map, is_relief_map)
CGAL_RELIEF_NAMED_PARAMETER(progress_callback_t, progress_callback, progress_callback)
CGAL_RELIEF_NAMED_PARAMETER(detail_scale_t, detail_scale, detail_scale)
CGAL_RELIEF_NAMED_PARAMETER(region_of_interest_map_t, region_of_interest_map, region_of_interest_map)
CGAL_RELIEF_NAMED_PARAMETER(component_map_t, component_map, component_map)
CGAL_RELIEF_NAMED_PARAMETER(constraint_iterations_t, constraint_iterations, constraint_iterations)
CGAL_RELIEF_NAMED_PARAMETER(step_length_t, step_length, step_length)
CGAL_RELIEF_NAMED_PARAMETER(transition_rings_t, transition_rings, transition_rings)
CGAL_RELIEF_NAMED_PARAMETER(keep_height_t, keep_height, keep_height)
CGAL_RELIEF_NAMED_PARAMETER(keep_edge_lengths_t, keep_edge_lengths, keep_edge_lengths)
