// The emitted headers' speed against the runtime's, side by side in one binary: per robot, the
// generated inverse_dynamics, mass_matrix, forward_dynamics and coriolis_vector + gravity_vector
// against the runtime's rnea, crba, aba and nonlinear_effects, ns per call over one shared pool of
// random states. Names pair up for bench/run.sh: ROBOT/emitted/FUNCTION and ROBOT/runtime/ALGORITHM.
//
// The runtime model comes from the same description as the header: UR5 and Panda from their C++
// transcription in tests/support/robots.hpp (no GiNaC), PUMA 560 and chain12 from robots/*.yaml
// through eomgen_core (only when the generator is built, EOMGEN_BENCH_HAVE_CORE); so do the trees,
// whose headers are generated at build time: Solo-12 on its floating base (robots/urdf/solo12.urdf,
// nq = 19, nv = 18) and the Panda with both fingers (panda_with_fingers.urdf, 9 joints). Before timing,
// every pair is checked to agree on the pool, so the two sides compute the same thing.
//
// PUMA 560 has joint friction: the emitted inverse_dynamics adds it and forward_dynamics subtracts
// it (a few operations per joint); the runtime has no friction model, so its side leaves it out.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pool.hpp"
#include "support/robots.hpp"
#include "generated/ur5.hpp"
#ifdef EOMGEN_BENCH_HAVE_CORE
#include "chain12.hpp"
#include "description/load.hpp"
#include "generated/puma560.hpp"
#include "model/to_runtime.hpp"
#include "panda.hpp"
#include "panda_tree.hpp"
#include "solo12.hpp"
#endif

using namespace eomgen;

namespace {

// One robot's emitted functions behind one name, so the registration below is written once.
#define EOMGEN_EMITTED(ns)                                                                              \
  struct ns##_emitted {                                                                                 \
    static constexpr int NQ = ns::nq, N = ns::nv;                                                       \
    using Q = ns::Configuration<double>;                                                                \
    using V = ns::Vector<double>;                                                                       \
    static V inverse_dynamics(const Q& q, const V& qd, const V& qdd) { return ns::inverse_dynamics(q, qd, qdd); } \
    static ns::Matrix<double> mass_matrix(const Q& q) { return ns::mass_matrix(q); }                   \
    static V forward_dynamics(const Q& q, const V& qd, const V& tau) { return ns::forward_dynamics(q, qd, tau); } \
    static V coriolis_vector(const Q& q, const V& qd) { return ns::coriolis_vector(q, qd); }            \
    static V gravity_vector(const Q& q) { return ns::gravity_vector(q); }                              \
    static V friction_torque(const V& qd) { return ns::friction_torque(qd); }                          \
  };

EOMGEN_EMITTED(ur5)
#ifdef EOMGEN_BENCH_HAVE_CORE
EOMGEN_EMITTED(panda)
EOMGEN_EMITTED(puma560)
EOMGEN_EMITTED(chain12)
EOMGEN_EMITTED(solo12)
EOMGEN_EMITTED(panda_tree)
#endif
#undef EOMGEN_EMITTED


/// The shared pool: q, qd, qdd and tau, fixed-size so that the emitted functions take them as they
/// are; the runtime's Eigen::Ref<const VectorXd> arguments bind to the same storage without a copy.
/// NQ > N: a floating base, whose quaternion (q[3..6]) is made unit.
template <int NQ, int N> struct Pool {
  using Q = Eigen::Matrix<double, NQ, 1>;
  using V = Eigen::Matrix<double, N, 1>;
  std::vector<Q> q;
  std::vector<V> qd, qdd, tau;
  Pool() {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0), accel(-5.0, 5.0), torque(-50.0, 50.0);
    const auto draw = [&](auto& dist, auto x) {
      for (int i = 0; i < x.size(); ++i) x[i] = dist(rng);
      return x;
    };
    for (std::size_t k = 0; k < pool_size; ++k) {
      Q qk = draw(angle, Q());
      if (NQ > N) qk.template segment<4>(3).normalize();
      q.push_back(qk);
      qd.push_back(draw(rate, V()));
      qdd.push_back(draw(accel, V()));
      tau.push_back(draw(torque, V()));
    }
  }
};

template <class A, class B> double relative(const A& a, const B& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-9);
}

/// The emitted functions against the runtime on the whole pool; exits when they disagree (a
/// header that does not match its runtime model would make the timings meaningless).
template <class E>
void check(const std::string& name, const Model<double>& model, const Pool<E::NQ, E::N>& s) {
  Data<double> data(model);
  double worst[4] = {};
  for (std::size_t k = 0; k < pool_size; ++k) {
    const auto friction = E::friction_torque(s.qd[k]);
    worst[0] = std::max(worst[0], relative(E::inverse_dynamics(s.q[k], s.qd[k], s.qdd[k]) - friction,
                                           rnea(model, data, s.q[k], s.qd[k], s.qdd[k])));
    worst[1] = std::max(worst[1], relative(E::mass_matrix(s.q[k]), crba(model, data, s.q[k])));
    const typename Pool<E::NQ, E::N>::V driving = s.tau[k] - friction;
    worst[2] = std::max(worst[2], relative(E::forward_dynamics(s.q[k], s.qd[k], s.tau[k]),
                                           aba(model, data, s.q[k], s.qd[k], driving)));
    worst[3] = std::max(worst[3], relative(E::coriolis_vector(s.q[k], s.qd[k]) + E::gravity_vector(s.q[k]),
                                           nonlinear_effects(model, data, s.q[k], s.qd[k])));
  }
  const char* what[4] = {"inverse_dynamics/rnea", "mass_matrix/crba", "forward_dynamics/aba", "c+g/nle"};
  for (int i = 0; i < 4; ++i) {
    if (worst[i] > 1e-8) {
      std::fprintf(stderr, "emitted_bench: %s: %s differ by %.3g (relative); not the same model\n", name.c_str(),
                   what[i], worst[i]);
      std::exit(1);
    }
  }
  std::fprintf(stderr, "emitted_bench: %s: emitted and runtime agree (worst relative difference %.1e)\n",
               name.c_str(), std::max(std::max(worst[0], worst[1]), std::max(worst[2], worst[3])));
}


template <class E> void register_robot(const std::string& name, const Model<double>& model) {
  using P = Pool<E::NQ, E::N>;
  const auto s = std::make_shared<const P>();
  check<E>(name, model, *s);
  const auto data = std::make_shared<Data<double>>(model);
  const auto m = std::make_shared<const Model<double>>(model);
  const std::string e = name + "/emitted/", r = name + "/runtime/";

  bench(e + "inverse_dynamics", s, [](const P& p, std::size_t k) {
    auto tau = E::inverse_dynamics(p.q[k], p.qd[k], p.qdd[k]);
    benchmark::DoNotOptimize(tau);
  });
  bench(r + "rnea", s, [m, data](const P& p, std::size_t k) {
    benchmark::DoNotOptimize(rnea(*m, *data, p.q[k], p.qd[k], p.qdd[k]).data());
  });

  bench(e + "mass_matrix", s, [](const P& p, std::size_t k) {
    auto M = E::mass_matrix(p.q[k]);
    benchmark::DoNotOptimize(M);
  });
  bench(r + "crba", s, [m, data](const P& p, std::size_t k) {
    benchmark::DoNotOptimize(crba(*m, *data, p.q[k]).data());
  });

  bench(e + "forward_dynamics", s, [](const P& p, std::size_t k) {
    auto qdd = E::forward_dynamics(p.q[k], p.qd[k], p.tau[k]);
    benchmark::DoNotOptimize(qdd);
  });
  bench(r + "aba", s, [m, data](const P& p, std::size_t k) {
    benchmark::DoNotOptimize(aba(*m, *data, p.q[k], p.qd[k], p.tau[k]).data());
  });

  bench(e + "coriolis_plus_gravity", s, [](const P& p, std::size_t k) {
    typename P::V h = E::coriolis_vector(p.q[k], p.qd[k]) + E::gravity_vector(p.q[k]);  // not auto: an expression
    benchmark::DoNotOptimize(h);
  });
  bench(r + "nle", s, [m, data](const P& p, std::size_t k) {
    benchmark::DoNotOptimize(nonlinear_effects(*m, *data, p.q[k], p.qd[k]).data());
  });
}

#ifdef EOMGEN_BENCH_HAVE_CORE
Model<double> runtime_model(const std::string& robot) {
  return model::to_runtime(description::load(std::string(EOMGEN_SOURCE_DIR) + "/robots/" + robot + ".yaml"));
}

Model<double> urdf_model(const std::string& path, bool floating_base) {
  description::LoadOptions options;
  options.floating_base = floating_base;
  return model::to_runtime(description::load(path, options));
}
#endif

}  // namespace

int main(int argc, char** argv) {
  register_robot<ur5_emitted>("ur5", testing::ur5());
#ifdef EOMGEN_BENCH_HAVE_CORE
  register_robot<panda_emitted>("panda", testing::panda());
  register_robot<puma560_emitted>("puma560", runtime_model("puma560"));
  register_robot<chain12_emitted>("chain12", runtime_model("chain12"));
  register_robot<solo12_emitted>("solo12", urdf_model(std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/solo12.urdf", true));
  register_robot<panda_tree_emitted>("panda_tree", urdf_model(EOMGEN_URDF_DIR "/panda_with_fingers.urdf", false));
#endif
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
