// SPDX-License-Identifier: BSD-3-Clause
// One fault of the kind GRAINPACK_PLANTED_FAULT names, built only by scripts/sanitizers.sh for
// tests/reliability/sanitizers_fail.sh: the sanitizer stage must fail on each.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

namespace {

volatile int sink = 0;

TEST(PlantedFault, CommitsIt) {
  const std::string kind = GRAINPACK_PLANTED_FAULT;
  if (kind == "race") {
    int shared = 0;  // written by two threads without a lock: ThreadSanitizer's data race
    std::thread a([&] { for (int k = 0; k < 1000; ++k) shared = shared + 1; });
    std::thread b([&] { for (int k = 0; k < 1000; ++k) shared = shared + 1; });
    a.join();
    b.join();
    sink = shared;
  } else if (kind == "heap_overflow") {
    char* p = static_cast<char*>(std::malloc(8));
    std::memset(p, 0, 8);
    sink = p[8 + sink];  // one past the end
    std::free(p);
  } else if (kind == "use_after_free") {
    int* p = static_cast<int*>(std::malloc(sizeof(int)));
    *p = 1;
    std::free(p);
    sink = *p;
  } else if (kind == "signed_overflow") {
    volatile int big = 2147483647;
    sink = big + 1;
  } else if (kind == "leak") {
    void* volatile lost = std::malloc(4096);
    lost = nullptr;
  } else {
    FAIL() << "unknown planted fault " << kind;
  }
}

}  // namespace
