// SPDX-License-Identifier: BSD-3-Clause
// Faults planted in the fuzz targets for tests/reliability/fuzz_fails.sh only (fuzz/run.sh with
// GP_FUZZ_PLANT=1 defines GP_FUZZ_PLANTED_FAULTS): they show that a crash, a leak and a hang each
// fail the fuzz stage. Never built into a real campaign.
#ifndef GRAINPACK_FUZZ_PLANTED_FAULTS_HPP
#define GRAINPACK_FUZZ_PLANTED_FAULTS_HPP

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

inline void gp_fuzz_planted_fault(const std::uint8_t* data, std::size_t size) {
#ifdef GP_FUZZ_PLANTED_FAULTS
  auto starts = [&](const char* word) { return size >= std::strlen(word) && std::memcmp(data, word, std::strlen(word)) == 0; };
  if (starts("CRASH")) __builtin_trap();
  if (starts("LEAK")) {
    volatile char* lost = static_cast<char*>(std::malloc(1024));
    lost[0] = 1;
    lost = nullptr;
  }
  if (starts("HANG"))
    for (volatile unsigned long spin = 0;; ++spin) {
    }
#else
  (void)data;
  (void)size;
#endif
}

#endif  // GRAINPACK_FUZZ_PLANTED_FAULTS_HPP
