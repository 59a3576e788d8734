// What a legged robot's whole-body controller calls, emitted against the runtime, side by side in
// one binary, ns per call over one shared pool of random states: Solo-12 (robots/urdf/solo12.urdf)
// and Go2 (robots/mjcf/go2.xml) on their floating bases, headers generated at build time.
//   ROBOT/emitted/center_of_mass_and_jacobian   against ROBOT/runtime/center_of_mass_and_jacobian
//   ROBOT/emitted/centroidal_momentum_and_bias   against ROBOT/runtime/centroidal_momentum_and_bias
//   ROBOT/emitted/contact_jacobian_and_bias      against ROBOT/runtime/contact_jacobian_and_bias
//     (tip frame 0, a foot: its Jacobian and its Jdot qd)
//   ROBOT/emitted/contact_forward_dynamics       against ROBOT/runtime/contact_forward_dynamics
//   ROBOT/emitted/impulse_dynamics               against ROBOT/runtime/impulse_dynamics
//     (the four feet in contact; the impulse plastic)
//   ROBOT/emitted/operational_space_inertia_inverse against ROBOT/runtime/operational_space_inertia_inverse
//     (foot 0's 6 x 6 Lambda^-1)
// Before timing, each pair is checked to agree on the pool.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "centroidal_go2.hpp"
#include "centroidal_solo12.hpp"
#include "description/load.hpp"
#include "eomgen/contact.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "pool.hpp"

using namespace eomgen;

namespace {


template <int NQ, int N> struct Pool {
  using Q = Eigen::Matrix<double, NQ, 1>;
  using V = Eigen::Matrix<double, N, 1>;
  std::vector<Q> q;
  std::vector<V> qd, tau;
  std::vector<V> tau_runtime;  // tau less the header's joint friction, which the runtime's h does not hold
  Pool() {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0), torque(-10.0, 10.0);
    for (std::size_t k = 0; k < pool_size; ++k) {
      Q qk;
      V vk, tk;
      for (int i = 0; i < NQ; ++i) qk[i] = angle(rng);
      qk.template segment<4>(3).normalize();
      for (int i = 0; i < N; ++i) vk[i] = rate(rng), tk[i] = torque(rng);
      q.push_back(qk);
      qd.push_back(vk);
      tau.push_back(tk);
    }
  }
};

template <class A, class B> double relative(const A& a, const B& b) { return (a - b).norm() / std::max(b.norm(), 1e-9); }


/// NS: the header's namespace, as a struct of its functions (the header's templates need no
/// instantiation here beyond the calls).
#define EOMGEN_CENTROIDAL(ns)                                                                                 \
  struct ns##_emitted {                                                                                       \
    static constexpr int NQ = ns::nq, N = ns::nv;                                                             \
    template <class Q> static auto center_of_mass(const Q& q) { return ns::center_of_mass(q); }               \
    template <class Q> static auto center_of_mass_jacobian(const Q& q) { return ns::center_of_mass_jacobian(q); } \
    template <class Q> static auto centroidal_momentum_matrix(const Q& q) { return ns::centroidal_momentum_matrix(q); } \
    template <class Q, class V> static auto centroidal_momentum_bias(const Q& q, const V& v) {                \
      return ns::centroidal_momentum_bias(q, v);                                                              \
    }                                                                                                         \
    template <class Q> static auto contact_jacobian(const Q& q) { return ns::contact_jacobian<0>(q); }        \
    template <class Q, class V> static auto contact_jacobian_dot_times_qd(const Q& q, const V& v) {           \
      return ns::contact_jacobian_dot_times_qd<0>(q, v);                                                      \
    }                                                                                                         \
    template <class Q, class V> static auto contact_dynamics(const Q& q, const V& v, const V& tau) {          \
      return ns::contact_forward_dynamics<0, 1, 2, 3>(q, v, tau);                                             \
    }                                                                                                         \
    template <class Q, class V> static auto impulse(const Q& q, const V& v) {                                 \
      return ns::impulse_dynamics<0, 1, 2, 3>(q, v, 0.0);                                                     \
    }                                                                                                         \
    template <class Q> static auto inertia_inverse(const Q& q) { return ns::operational_space_inertia_inverse<0>(q); } \
    template <class V> static auto friction(const V& v) { return ns::friction_torque(v); }                    \
  };
EOMGEN_CENTROIDAL(centroidal_solo12)
EOMGEN_CENTROIDAL(centroidal_go2)
#undef EOMGEN_CENTROIDAL

template <class E> void register_robot(const std::string& name, const Model<double>& model) {
  using P = Pool<E::NQ, E::N>;
  const auto pool = std::make_shared<P>();
  for (std::size_t k = 0; k < pool_size; ++k) pool->tau_runtime.push_back(pool->tau[k] - E::friction(pool->qd[k]));
  const std::shared_ptr<const P> s = pool;
  const auto data = std::make_shared<Data<double>>(model);
  const auto m = std::make_shared<const Model<double>>(model);
  // The emitted functions against the runtime on the whole pool, before any timing.
  double worst = 0;
  Matrix3X<double> J3(3, E::N);
  Matrix6X<double> J6(6, E::N);
  for (std::size_t k = 0; k < pool_size; ++k) {
    worst = std::max(worst, relative(E::center_of_mass(s->q[k]), center_of_mass(model, *data, s->q[k])));
    center_of_mass_jacobian(model, *data, s->q[k], J3);
    worst = std::max(worst, relative(E::center_of_mass_jacobian(s->q[k]), J3));
    centroidal_momentum_matrix(model, *data, s->q[k], J6);
    worst = std::max(worst, relative(E::centroidal_momentum_matrix(s->q[k]), J6));
    worst = std::max(worst, relative(E::centroidal_momentum_bias(s->q[k], s->qd[k]), centroidal_momentum_bias(model, *data, s->q[k], s->qd[k])));
    contact_jacobian(model, *data, s->q[k], J3, 0);
    worst = std::max(worst, relative(E::contact_jacobian(s->q[k]), J3));
    worst = std::max(worst, relative(E::contact_jacobian_dot_times_qd(s->q[k], s->qd[k]),
                                     contact_jacobian_dot_times_qd(model, *data, s->q[k], s->qd[k], 0)));
  }
  // The runtime's contact outputs, made once: the four feet, a velocity, a force, a 6 x 6.
  struct Out {
    Eigen::VectorXi feet = (Eigen::VectorXi(4) << 0, 1, 2, 3).finished();
    VectorX<double> v = VectorX<double>(E::N), f = VectorX<double>(12);
    Mat6<double> L;
  };
  const auto out = std::make_shared<Out>();
  for (std::size_t k = 0; k < pool_size; ++k) {
    const auto c = E::contact_dynamics(s->q[k], s->qd[k], s->tau[k]);
    contact_forward_dynamics(model, *data, s->q[k], s->qd[k], s->tau_runtime[k], out->feet, out->v, out->f);
    worst = std::max({worst, relative(c.qdd, out->v), relative(c.lambda, out->f)});
    const auto i = E::impulse(s->q[k], s->qd[k]);
    impulse_dynamics(model, *data, s->q[k], s->qd[k], 0.0, out->feet, out->v, out->f);
    worst = std::max({worst, relative(i.qd_plus, out->v), relative(i.impulse, out->f)});
    operational_space_inertia_inverse(model, *data, s->q[k], 0, out->L);
    worst = std::max(worst, relative(E::inertia_inverse(s->q[k]), out->L));
  }
  if (worst > 1e-8) {
    std::fprintf(stderr, "centroidal_bench: %s: emitted and runtime differ by %.3g (relative); not the same model\n", name.c_str(), worst);
    std::exit(1);
  }
  std::fprintf(stderr, "centroidal_bench: %s: emitted and runtime agree (worst relative difference %.1e)\n", name.c_str(), worst);
  const std::string e = name + "/emitted/", r = name + "/runtime/";
  bench(e + "center_of_mass_and_jacobian", s, [](const P& p, std::size_t k) {
    auto c = E::center_of_mass(p.q[k]);
    auto J = E::center_of_mass_jacobian(p.q[k]);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(J);
  });
  // The runtime's outputs allocated once, outside the timing.
  const auto out3 = std::make_shared<Matrix3X<double>>(3, E::N);
  const auto out6 = std::make_shared<Matrix6X<double>>(6, E::N);
  bench(r + "center_of_mass_and_jacobian", s, [m, data, out3](const P& p, std::size_t k) {
    auto c = center_of_mass(*m, *data, p.q[k]);
    center_of_mass_jacobian(*m, *data, p.q[k], *out3);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(out3->data());
  });
  bench(e + "centroidal_momentum_and_bias", s, [](const P& p, std::size_t k) {
    auto A = E::centroidal_momentum_matrix(p.q[k]);
    auto b = E::centroidal_momentum_bias(p.q[k], p.qd[k]);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(b);
  });
  bench(r + "centroidal_momentum_and_bias", s, [m, data, out6](const P& p, std::size_t k) {
    centroidal_momentum_matrix(*m, *data, p.q[k], *out6);
    auto b = centroidal_momentum_bias(*m, *data, p.q[k], p.qd[k]);
    benchmark::DoNotOptimize(out6->data());
    benchmark::DoNotOptimize(b);
  });
  bench(e + "contact_jacobian_and_bias", s, [](const P& p, std::size_t k) {
    auto J = E::contact_jacobian(p.q[k]);
    auto b = E::contact_jacobian_dot_times_qd(p.q[k], p.qd[k]);
    benchmark::DoNotOptimize(J);
    benchmark::DoNotOptimize(b);
  });
  bench(r + "contact_jacobian_and_bias", s, [m, data, out3](const P& p, std::size_t k) {
    contact_jacobian(*m, *data, p.q[k], *out3, 0);
    auto b = contact_jacobian_dot_times_qd(*m, *data, p.q[k], p.qd[k], 0);
    benchmark::DoNotOptimize(out3->data());
    benchmark::DoNotOptimize(b);
  });
  bench(e + "contact_forward_dynamics", s, [](const P& p, std::size_t k) {
    auto c = E::contact_dynamics(p.q[k], p.qd[k], p.tau[k]);
    benchmark::DoNotOptimize(c);
  });
  bench(r + "contact_forward_dynamics", s, [m, data, out](const P& p, std::size_t k) {
    contact_forward_dynamics(*m, *data, p.q[k], p.qd[k], p.tau_runtime[k], out->feet, out->v, out->f);
    benchmark::DoNotOptimize(out->v.data());
    benchmark::DoNotOptimize(out->f.data());
  });
  bench(e + "impulse_dynamics", s, [](const P& p, std::size_t k) {
    auto i = E::impulse(p.q[k], p.qd[k]);
    benchmark::DoNotOptimize(i);
  });
  bench(r + "impulse_dynamics", s, [m, data, out](const P& p, std::size_t k) {
    impulse_dynamics(*m, *data, p.q[k], p.qd[k], 0.0, out->feet, out->v, out->f);
    benchmark::DoNotOptimize(out->v.data());
    benchmark::DoNotOptimize(out->f.data());
  });
  bench(e + "operational_space_inertia_inverse", s, [](const P& p, std::size_t k) {
    auto L = E::inertia_inverse(p.q[k]);
    benchmark::DoNotOptimize(L);
  });
  bench(r + "operational_space_inertia_inverse", s, [m, data, out](const P& p, std::size_t k) {
    operational_space_inertia_inverse(*m, *data, p.q[k], 0, out->L);
    benchmark::DoNotOptimize(out->L.data());
  });
}

Model<double> floating_model(const std::string& path) {
  description::LoadOptions options;
  options.floating_base = path.size() > 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;  // an MJCF's freejoint is its own
  return model::to_runtime(description::load(path, options));
}

}  // namespace

int main(int argc, char** argv) {
  register_robot<centroidal_solo12_emitted>("solo12", floating_model(std::string(EOMGEN_SOURCE_DIR) + "/robots/urdf/solo12.urdf"));
  register_robot<centroidal_go2_emitted>("go2", floating_model(std::string(EOMGEN_SOURCE_DIR) + "/robots/mjcf/go2.xml"));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
