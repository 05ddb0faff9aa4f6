// SPDX-License-Identifier: BSD-3-Clause
// The tables compiled into the library (generated from tables/ by cmake/embed_table.cmake).
#ifndef GRAINPACK_SRC_BUILTIN_TABLE_HPP
#define GRAINPACK_SRC_BUILTIN_TABLE_HPP

#include <string_view>

#include "table.hpp"

namespace grainpack::detail {
// Family::any: the default table; dendritic, globular: that family's DEM table, empty text when
// this build has none.
std::string_view builtin_table_text(Family f);
std::string_view builtin_table_name(Family f);
}  // namespace grainpack::detail

#endif  // GRAINPACK_SRC_BUILTIN_TABLE_HPP
