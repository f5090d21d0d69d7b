// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the Relief package. CGAL 5.5 cannot be extended with new
// member chainers, so each package parameter is a free function in
// `CGAL::Relief::parameters` that either starts a pack or appends to one. The
// CGAL chainers (`.vertex_point_map(...)`) can be called on any pack it returns.

#ifndef CGAL_RELIEF_PARAMETERS_H
#define CGAL_RELIEF_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Relief {

namespace internal_np {

#define CGAL_RELIEF_NAMED_PARAMETER(TAG, VALUE, FUNCTION) enum TAG { VALUE };
#include <CGAL/Relief/internal/parameter_list.h>
#undef CGAL_RELIEF_NAMED_PARAMETER

} // namespace internal_np

/// \ingroup PkgReliefRef
/// Named parameters of the package; CGAL's own (`CGAL::parameters::...`) are
/// accepted everywhere too.
namespace parameters {

using namespace CGAL::parameters;

#define CGAL_RELIEF_NAMED_PARAMETER(TAG, VALUE, FUNCTION)                                   \
  template <typename T>                                                                    \
  CGAL::Named_function_parameters<T, internal_np::TAG> FUNCTION(const T& value)            \
  {                                                                                        \
    return CGAL::Named_function_parameters<T, internal_np::TAG>(value);                    \
  }                                                                                        \
  template <typename T, typename T2, typename Tag2, typename Base2>                        \
  CGAL::Named_function_parameters<T, internal_np::TAG,                                     \
                                  CGAL::Named_function_parameters<T2, Tag2, Base2> >       \
  FUNCTION(const T& value, const CGAL::Named_function_parameters<T2, Tag2, Base2>& np)     \
  {                                                                                        \
    return CGAL::Named_function_parameters<T, internal_np::TAG,                            \
                                           CGAL::Named_function_parameters<T2, Tag2, Base2> >(value, np); \
  }
#include <CGAL/Relief/internal/parameter_list.h>
#undef CGAL_RELIEF_NAMED_PARAMETER

} // namespace parameters
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_PARAMETERS_H
