// SPDX-License-Identifier: BSD-3-Clause
// How long one cache line takes to cross between two cores: two threads hand a counter back and
// forth; a round trip is two crossings. (On the 2-core dev VM: ~480 ns, docs/benchmarks.md 7.)
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

namespace {
alignas(64) std::atomic<int> baton{0};
}

int main() {
  const int rounds = 200000;
  std::thread partner([] {
    for (int i = 0; i < rounds; ++i) {
      while (baton.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      baton.store(2 * i + 2, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < rounds; ++i) {
    baton.store(2 * i + 1, std::memory_order_release);
    while (baton.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  partner.join();
  std::printf("round trip %.0f ns\n", std::chrono::duration<double, std::nano>(t1 - t0).count() / rounds);
}
