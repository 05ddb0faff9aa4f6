// SPDX-License-Identifier: BSD-3-Clause
// The DEM case-file reader: "key = value" lines, documented in docs/dem_case_format.md, into a
// resolved Case (case.hpp; the resolve step: resolve.hpp).
#ifndef GRAINPACK_PRECOMPUTE_DEM_CASE_FILE_HPP
#define GRAINPACK_PRECOMPUTE_DEM_CASE_FILE_HPP

#include <string>
#include <vector>

#include "case.hpp"

namespace grainpack::dem {

// Parses and resolves a case file; errors name the file, line, key and value.
Case read_case(const std::string& path);
Case parse_case(const std::string& text, const std::string& name);
// The keys a case file may hold.
std::vector<std::string> case_file_keys();

}  // namespace grainpack::dem

#endif  // GRAINPACK_PRECOMPUTE_DEM_CASE_FILE_HPP
