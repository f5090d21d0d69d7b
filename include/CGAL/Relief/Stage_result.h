// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_STAGE_RESULT_H
#define CGAL_RELIEF_STAGE_RESULT_H

#include <string>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// Outcome of one stage. A stage never throws on bad geometry: it returns
/// `success == false` and says why in `message`, and leaves its outputs untouched.
struct Stage_result
{
  /// `true` when the outputs were written.
  bool success = true;
  /// Why the stage failed, or a warning when it succeeded; empty otherwise.
  std::string message;

  explicit operator bool() const { return success; }
};

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_STAGE_RESULT_H
