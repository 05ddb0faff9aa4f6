// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the DEM case reader refuses bad input with std::runtime_error (naming file,
// line, key, value), never anything else.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "case_file.hpp"
#include "resolve.hpp"

#include "planted_faults.hpp"  // empty unless GP_FUZZ_PLANTED_FAULTS

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gp_fuzz_planted_fault(data, size);
  try {
    const auto c = grainpack::dem::parse_case(std::string(reinterpret_cast<const char*>(data), size), "fuzz.case");
    (void)grainpack::dem::case_hash(c);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
