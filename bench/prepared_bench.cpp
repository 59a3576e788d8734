// Run-time parameters at no run-time cost: the Staubli RX-90 with all 60 standard inertial
// parameters in Params (robots/rx90.yaml), ns per call over one pool of random states, of
// - inverse_dynamics given the Params (it computes their own part first),
// - inverse_dynamics given a Prepared (prepare(p) once: the Params' part read),
// - the same arm at its default values as numbers (--param gravity: the 60 folded),
// - inverse_dynamics_base(q, qd, qdd, beta) over the base parameters, and base_regressor * beta;
// and prepare(p) itself. Before timing, every form is checked to give the same torques.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "pool.hpp"
#include "rx90_numbers.hpp"
#include "rx90_params.hpp"

namespace {

struct Pool {
  std::vector<rx90_params::Configuration<double>> q;
  std::vector<rx90_params::Vector<double>> qd, qdd;
  rx90_params::Params p;
  rx90_params::Prepared prepared;
  rx90_params::BaseParameterVector<double> beta;
};

std::shared_ptr<const Pool> make_pool() {
  auto s = std::make_shared<Pool>();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (std::size_t k = 0; k < pool_size; ++k) {
    s->q.push_back(rx90_params::Configuration<double>::NullaryExpr([&] { return u(rng); }));
    s->qd.push_back(rx90_params::Vector<double>::NullaryExpr([&] { return u(rng); }));
    s->qdd.push_back(rx90_params::Vector<double>::NullaryExpr([&] { return u(rng); }));
  }
  s->prepared = rx90_params::prepare(s->p);
  s->beta = rx90_params::base_parameters(rx90_params::standard_parameters(s->p));
  double worst = 0;
  for (std::size_t k = 0; k < pool_size; ++k) {
    const auto tau = rx90_numbers::inverse_dynamics(s->q[k], s->qd[k], s->qdd[k]);
    for (const auto& other : {rx90_params::inverse_dynamics(s->q[k], s->qd[k], s->qdd[k], s->p),
                              rx90_params::inverse_dynamics(s->q[k], s->qd[k], s->qdd[k], s->prepared),
                              rx90_params::inverse_dynamics_base(s->q[k], s->qd[k], s->qdd[k], s->beta),
                              rx90_params::Vector<double>(rx90_params::base_regressor(s->q[k], s->qd[k], s->qdd[k]) * s->beta)})
      worst = std::max(worst, (other - tau).norm() / std::max(1.0, tau.norm()));
  }
  if (worst > 1e-10) {
    std::fprintf(stderr, "prepared_bench: the forms differ by %g\n", worst);
    std::exit(1);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::shared_ptr<const Pool> s = make_pool();
  bench("rx90/inverse_dynamics/params", s, [](const Pool& p, std::size_t k) {
    benchmark::DoNotOptimize(rx90_params::inverse_dynamics(p.q[k], p.qd[k], p.qdd[k], p.p));
  });
  bench("rx90/inverse_dynamics/prepared", s, [](const Pool& p, std::size_t k) {
    benchmark::DoNotOptimize(rx90_params::inverse_dynamics(p.q[k], p.qd[k], p.qdd[k], p.prepared));
  });
  bench("rx90/inverse_dynamics/numbers", s, [](const Pool& p, std::size_t k) {
    benchmark::DoNotOptimize(rx90_numbers::inverse_dynamics(p.q[k], p.qd[k], p.qdd[k]));
  });
  bench("rx90/inverse_dynamics_base", s, [](const Pool& p, std::size_t k) {
    benchmark::DoNotOptimize(rx90_params::inverse_dynamics_base(p.q[k], p.qd[k], p.qdd[k], p.beta));
  });
  bench("rx90/base_regressor_times_beta", s, [](const Pool& p, std::size_t k) {
    benchmark::DoNotOptimize(rx90_params::Vector<double>(rx90_params::base_regressor(p.q[k], p.qd[k], p.qdd[k]) * p.beta));
  });
  bench("rx90/prepare", s, [](const Pool& p, std::size_t) { benchmark::DoNotOptimize(rx90_params::prepare(p.p)); });
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
}
