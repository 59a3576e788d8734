// What the benchmarks of emitted functions share: a pool of states cycled through, so that no
// call sees the inputs of the one before, and one Google Benchmark per function over it.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <string>

constexpr std::size_t pool_size = 256;  // a power of two: the index wraps with a mask

/// Registers `name`: call(pool, k) for k = 0, 1, ... pool_size - 1, 0, ...
template <class Pool, class Call> void bench(const std::string& name, std::shared_ptr<const Pool> s, Call call) {
  benchmark::RegisterBenchmark(name.c_str(), [s, call](benchmark::State& state) {
    std::size_t k = 0;
    for (auto _ : state) {
      call(*s, k);
      k = (k + 1) & (pool_size - 1);
    }
  });
}
