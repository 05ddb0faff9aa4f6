// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the table reader must refuse any input with FormatError or VersionError,
// never crash, hang, leak or throw anything else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "errors.hpp"
#include "table.hpp"

#include "planted_faults.hpp"  // empty unless GP_FUZZ_PLANTED_FAULTS

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gp_fuzz_planted_fault(data, size);
  try {
    grainpack::detail::parse_table(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  } catch (const grainpack::detail::FormatError&) {
  } catch (const grainpack::detail::VersionError&) {
  }
  return 0;
}
