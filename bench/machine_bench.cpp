// The machine's own ceiling for two threads: the same arithmetic loop on one thread, then split
// over two, no memory traffic and no sharing. On a machine whose two cores slow each other down
// (shared caches, power, a hypervisor's scheduling), no renderer can go faster than this ratio;
// docs/performance.md quotes it beside the frame's speed-up.
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

namespace {

// A dependent chain of integer multiply-adds: the compiler cannot vectorise or drop it.
std::uint64_t spin(std::uint64_t steps, std::uint64_t seed) {
  std::uint64_t x = seed;
  for (std::uint64_t i = 0; i < steps; ++i) x = x * 6364136223846793005ull + 1442695040888963407ull;
  return x;
}

void machineSpin(benchmark::State& state) {
  const int threads = int(state.range(0));
  constexpr std::uint64_t total = 50'000'000;
  for (auto _ : state) {
    std::vector<std::uint64_t> out(static_cast<std::size_t>(threads));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&out, t, threads] {
        out[std::size_t(t)] = spin(total / std::uint64_t(threads), std::uint64_t(t));
      });
    }
    for (std::thread& t : pool) t.join();
    benchmark::DoNotOptimize(out.data());
  }
}

}  // namespace

BENCHMARK(machineSpin)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
