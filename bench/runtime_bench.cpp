// The runtime's speed: RNEA, CRBA, h = c + g and ABA per robot, ns per call, over a pool of random
// states (so neither the branch predictor nor the optimizer sees one state).
#include <benchmark/benchmark.h>

#include "support/robots.hpp"

using namespace eomgen;
using namespace eomgen::testing;

namespace {

struct States {
  std::vector<VectorX<double>> q, qd, qdd;
  explicit States(int n) {
    std::mt19937 rng(2024);
    for (int k = 0; k < 256; ++k) {
      q.push_back(random_state(rng, n, 3.0));
      qd.push_back(random_state(rng, n, 2.0));
      qdd.push_back(random_state(rng, n, 5.0));
    }
  }
};

template <class Call> void run(benchmark::State& state, const Model<double>& model, Call call) {
  Data<double> data(model);
  const States s(model.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    call(model, data, s, k);
    k = (k + 1) & 255;
  }
}

void register_robot(const std::string& name, const Model<double>& model) {
  benchmark::RegisterBenchmark((name + "/rnea").c_str(), [model](benchmark::State& st) {
    run(st, model, [](auto& m, auto& d, auto& s, std::size_t k) {
      benchmark::DoNotOptimize(rnea(m, d, s.q[k], s.qd[k], s.qdd[k]).data());
    });
  });
  benchmark::RegisterBenchmark((name + "/crba").c_str(), [model](benchmark::State& st) {
    run(st, model, [](auto& m, auto& d, auto& s, std::size_t k) { benchmark::DoNotOptimize(crba(m, d, s.q[k]).data()); });
  });
  benchmark::RegisterBenchmark((name + "/nle").c_str(), [model](benchmark::State& st) {
    run(st, model, [](auto& m, auto& d, auto& s, std::size_t k) {
      benchmark::DoNotOptimize(nonlinear_effects(m, d, s.q[k], s.qd[k]).data());
    });
  });
  benchmark::RegisterBenchmark((name + "/aba").c_str(), [model](benchmark::State& st) {
    run(st, model, [](auto& m, auto& d, auto& s, std::size_t k) {
      benchmark::DoNotOptimize(aba(m, d, s.q[k], s.qd[k], s.qdd[k]).data());
    });
  });
  benchmark::RegisterBenchmark((name + "/coriolis_matrix").c_str(), [model](benchmark::State& st) {
    run(st, model, [](auto& m, auto& d, auto& s, std::size_t k) {
      benchmark::DoNotOptimize(coriolis_matrix(m, d, s.q[k], s.qd[k]).data());
    });
  });
  benchmark::RegisterBenchmark((name + "/forward_dynamics_ldlt").c_str(), [model](benchmark::State& st) {
    run(st, model, [](auto& m, auto& d, auto& s, std::size_t k) {
      benchmark::DoNotOptimize(forward_dynamics(m, d, s.q[k], s.qd[k], s.qdd[k]).data());
    });
  });
}

}  // namespace

int main(int argc, char** argv) {
  register_robot("ur5", ur5());
  register_robot("panda", panda());
  register_robot("chain12", random_chain(12, 12));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
