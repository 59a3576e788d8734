// The header's batch forms (NAME_batch: many states at once, a state to each SIMD lane) against
// the same function called in a loop over the states, as a controller builds them (-march=native,
// the header alone): the UR5, the Panda and Solo-12 on its floating base, generated at build time.
// For each robot, function and N (64, an MPC horizon's nodes; 4096, a sampling planner's or a
// learner's batch): name/function/loop/N and name/function/batch/N, both reporting states per
// second (items_per_second). Before timing, each batch is compared with the loop at every state
// and the largest difference printed (the header tests prove them equal).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "batch_panda.hpp"
#include "batch_solo12.hpp"
#include "batch_ur5.hpp"

namespace {

/// N random states of a robot: q (nq x N, a floating base's quaternion unit), and qd, qdd or tau
/// (nv x N each).
template <int NQ, int NV>
struct States {
  Eigen::MatrixXd q, qd, qdd;
  States(Eigen::Index n, bool floating_base) : q(NQ, n), qd(NV, n), qdd(NV, n) {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0);
    for (Eigen::Index j = 0; j < n; ++j) {
      for (int i = 0; i < NQ; ++i) q(i, j) = angle(rng);
      if (floating_base) q.col(j).segment<4>(3).normalize();
      for (int i = 0; i < NV; ++i) qd(i, j) = rate(rng), qdd(i, j) = rate(rng);
    }
  }
};

/// Registers name/loop/N and name/batch/N for scalar(q_j, qd_j, qdd_j) and batch(Q, QD, QDD),
/// after printing their largest difference at the states (relative to max(1, |scalar|)).
template <int NQ, int NV, class Scalar, class Batch>
void compare(const std::string& name, bool floating_base, Scalar scalar, Batch batch) {
  for (const Eigen::Index n : {Eigen::Index(64), Eigen::Index(4096)}) {
    const auto s = std::make_shared<const States<NQ, NV>>(n, floating_base);
    const Eigen::MatrixXd out = batch(s->q, s->qd, s->qdd);
    double worst = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto r = scalar(s->q.col(j), s->qd.col(j), s->qdd.col(j));
      const Eigen::Map<const Eigen::VectorXd> want(r.data(), r.size());
      worst = std::max(worst, (out.col(j) - want).norm() / std::max(1.0, want.norm()));
    }
    std::printf("%s at %ld states: batch - loop, largest relative difference %.1e\n", name.c_str(), long(n), worst);
    const std::string suffix = "/" + std::to_string(n);
    benchmark::RegisterBenchmark((name + "/loop" + suffix).c_str(), [s, scalar, n](benchmark::State& state) {
      for (auto _ : state)
        for (Eigen::Index j = 0; j < n; ++j) {
          auto r = scalar(s->q.col(j), s->qd.col(j), s->qdd.col(j));
          benchmark::DoNotOptimize(r);
        }
      state.SetItemsProcessed(state.iterations() * n);
    });
    benchmark::RegisterBenchmark((name + "/batch" + suffix).c_str(), [s, batch](benchmark::State& state) {
      for (auto _ : state) {
        auto r = batch(s->q, s->qd, s->qdd);
        benchmark::DoNotOptimize(r.data());
      }
      state.SetItemsProcessed(state.iterations() * s->q.cols());
    });
  }
}

/// The five functions of one header: inverse and forward dynamics, the mass matrix, and the
/// derivatives of both dynamics.
#define EOMGEN_BATCH_BENCH(ns, label)                                                                                          \
  do {                                                                                                                          \
    constexpr int nq = ns::nq, nv = ns::nv;                                                                                     \
    const bool fb = ns::floating_base;                                                                                          \
    using C = ns::Configuration<double>;                                                                                        \
    using V = ns::Vector<double>;                                                                                               \
    compare<nq, nv>(label "/inverse_dynamics", fb,                                                                              \
                    [](const auto& q, const auto& qd, const auto& qdd) { return ns::inverse_dynamics(C(q), V(qd), V(qdd)); },  \
                    [](const auto& q, const auto& qd, const auto& qdd) { return ns::inverse_dynamics_batch(q, qd, qdd); });   \
    compare<nq, nv>(label "/mass_matrix", fb, [](const auto& q, const auto&, const auto&) { return ns::mass_matrix(C(q)); },   \
                    [](const auto& q, const auto&, const auto&) { return ns::mass_matrix_batch(q); });                         \
    compare<nq, nv>(label "/forward_dynamics", fb,                                                                              \
                    [](const auto& q, const auto& qd, const auto& tau) { return ns::forward_dynamics(C(q), V(qd), V(tau)); },  \
                    [](const auto& q, const auto& qd, const auto& tau) { return ns::forward_dynamics_batch(q, qd, tau); });   \
    compare<nq, nv>(                                                                                                            \
        label "/inverse_dynamics_derivatives", fb,                                                                              \
        [](const auto& q, const auto& qd, const auto& qdd) {                                                                    \
          const auto d = ns::inverse_dynamics_derivatives(C(q), V(qd), V(qdd));                                                 \
          Eigen::Matrix<double, nv, 2 * nv> r;                                                                                  \
          r << d.dtau_dq, d.dtau_dqd;                                                                                           \
          return r;                                                                                                             \
        },                                                                                                                      \
        [](const auto& q, const auto& qd, const auto& qdd) { return ns::inverse_dynamics_derivatives_batch(q, qd, qdd); });     \
    compare<nq, nv>(                                                                                                            \
        label "/forward_dynamics_derivatives", fb,                                                                              \
        [](const auto& q, const auto& qd, const auto& tau) {                                                                    \
          const auto d = ns::forward_dynamics_derivatives(C(q), V(qd), V(tau));                                                 \
          Eigen::Matrix<double, nv, 3 * nv> r;                                                                                  \
          r << d.dqdd_dq, d.dqdd_dqd, d.dqdd_dtau;                                                                              \
          return r;                                                                                                             \
        },                                                                                                                      \
        [](const auto& q, const auto& qd, const auto& tau) { return ns::forward_dynamics_derivatives_batch(q, qd, tau); });     \
  } while (false)

}  // namespace

int main(int argc, char** argv) {
  std::printf("lanes: %d doubles\n", batch_ur5::detail::batch_lanes<double>);
  EOMGEN_BATCH_BENCH(batch_ur5, "ur5");
  EOMGEN_BATCH_BENCH(batch_panda, "panda");
  EOMGEN_BATCH_BENCH(batch_solo12, "solo12");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
