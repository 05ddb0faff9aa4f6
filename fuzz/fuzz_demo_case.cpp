// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the demo's case reader refuses bad input with std::runtime_error, never
// anything else.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "mushy1d.hpp"

#include "planted_faults.hpp"  // empty unless GP_FUZZ_PLANTED_FAULTS

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gp_fuzz_planted_fault(data, size);
  try {
    (void)mushy::parse_config(std::string(reinterpret_cast<const char*>(data), size), "fuzz.case");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
