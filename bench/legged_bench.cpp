// A legged robot's header functions as a controller builds them (-march=native, the header alone,
// no runtime): Solo-12 (robots/urdf/solo12.urdf on its floating base, generated at build time), ns
// per call over one shared pool of random states, each name the computation of the reference
// figures for Pinocchio 3.7 in docs/benchmarks.md:
//   solo12/center_of_mass_and_jacobian, solo12/centroidal_momentum_and_bias,
//   solo12/contact_jacobian_and_bias (foot 0), solo12/contact_forward_dynamics (four feet),
//   solo12/impulse_dynamics (four feet, plastic), solo12/operational_space_inertia_inverse and
//   solo12/operational_space_inertia (foot 0), and solo12/dynamics_terms for scale.
// centroidal_bench.cpp checks the same functions against the runtime (without -march=native).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "legged_solo12.hpp"
#include "pool.hpp"

namespace {

namespace robot = legged_solo12;

struct Pool {
  std::vector<robot::Configuration<double>> q;
  std::vector<robot::Vector<double>> qd, tau;
  Pool() {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0), torque(-10.0, 10.0);
    for (std::size_t k = 0; k < pool_size; ++k) {
      robot::Configuration<double> qk;
      robot::Vector<double> vk, tk;
      for (int i = 0; i < robot::nq; ++i) qk[i] = angle(rng);
      qk.segment<4>(3).normalize();
      for (int i = 0; i < robot::nv; ++i) vk[i] = rate(rng), tk[i] = torque(rng);
      q.push_back(qk);
      qd.push_back(vk);
      tau.push_back(tk);
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  using P = Pool;
  const std::shared_ptr<const P> s = std::make_shared<const P>();
  bench("solo12/center_of_mass_and_jacobian", s, [](const P& p, std::size_t k) {
    auto c = robot::center_of_mass(p.q[k]);
    auto J = robot::center_of_mass_jacobian(p.q[k]);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(J);
  });
  bench("solo12/centroidal_momentum_and_bias", s, [](const P& p, std::size_t k) {
    auto A = robot::centroidal_momentum_matrix(p.q[k]);
    auto b = robot::centroidal_momentum_bias(p.q[k], p.qd[k]);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(b);
  });
  bench("solo12/contact_jacobian_and_bias", s, [](const P& p, std::size_t k) {
    auto J = robot::contact_jacobian<0>(p.q[k]);
    auto b = robot::contact_jacobian_dot_times_qd<0>(p.q[k], p.qd[k]);
    benchmark::DoNotOptimize(J);
    benchmark::DoNotOptimize(b);
  });
  bench("solo12/contact_forward_dynamics", s, [](const P& p, std::size_t k) {
    auto c = robot::contact_forward_dynamics<0, 1, 2, 3>(p.q[k], p.qd[k], p.tau[k]);
    benchmark::DoNotOptimize(c);
  });
  bench("solo12/impulse_dynamics", s, [](const P& p, std::size_t k) {
    auto i = robot::impulse_dynamics<0, 1, 2, 3>(p.q[k], p.qd[k], 0.0);
    benchmark::DoNotOptimize(i);
  });
  bench("solo12/operational_space_inertia_inverse", s, [](const P& p, std::size_t k) {
    auto L = robot::operational_space_inertia_inverse<0>(p.q[k]);
    benchmark::DoNotOptimize(L);
  });
  bench("solo12/operational_space_inertia", s, [](const P& p, std::size_t k) {
    auto L = robot::operational_space_inertia<0>(p.q[k]);
    benchmark::DoNotOptimize(L);
  });
  bench("solo12/dynamics_terms", s, [](const P& p, std::size_t k) {
    auto t = robot::dynamics_terms(p.q[k], p.qd[k]);
    benchmark::DoNotOptimize(t);
  });
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
