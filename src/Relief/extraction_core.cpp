// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The extraction pipeline with the default solver, compiled once for the
// programs that define CGAL_RELIEF_SEPARATE_EXTRACTION_CORE (target
// CGAL::Relief_extraction_core). The library stays header-only: without the
// macro every translation unit instantiates the pipeline itself.

#include <CGAL/Relief/internal/extraction_pipeline.h>

namespace CGAL {
namespace Relief {
namespace internal {

template Extraction_output extract_core<Default_solver>(const Mesh_arrays&, const Extraction_options&,
                                                        Default_solver&, const Progress&);

} // namespace internal
} // namespace Relief
} // namespace CGAL
