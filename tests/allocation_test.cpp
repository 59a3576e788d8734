// No algorithm call allocates: the global operator new is replaced by one that counts (and, with
// glibc, malloc, which Eigen allocates with), and every call is made with the counter watching
// after a first warm-up call.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "support/robots.hpp"

// g++ sees the replaced operator new inline and warns that free() does not match it; it does.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> allocations{0};
}

// Eigen allocates its dynamic matrices and temporaries with std::malloc, not operator new: with
// glibc, malloc itself is counted too, by a definition of it here that forwards to glibc's own.
// Not under AddressSanitizer, whose malloc this would bypass (operator new is counted there).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EOMGEN_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define EOMGEN_ASAN 1
#endif
#if defined(__GLIBC__) && !defined(EOMGEN_ASAN)
#define EOMGEN_COUNT_MALLOC 1
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  ++allocations;
  return __libc_malloc(size);
}
#else
#define EOMGEN_COUNT_MALLOC 0
#endif

void* operator new(std::size_t size) {
  if (!EOMGEN_COUNT_MALLOC) ++allocations;  // otherwise counted by malloc
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace eomgen;
using namespace eomgen::testing;

namespace {
template <class F> long allocations_in(F&& call) {
  call();  // warm-up, outside the count
  const long before = allocations.load();
  for (int k = 0; k < 3; ++k) call();
  return allocations.load() - before;
}

/// `model` with its last joint coupled to the one before (-0.5 times it, 0.3 off): the
/// algorithms expand and contract through their Data's buffers.
Model<double> coupled(Model<double> model) {
  const int n = model.joints();
  std::vector<int> coordinate;
  for (int i = 0; i < n; ++i) coordinate.push_back(std::min(i, n - 2));
  std::vector<double> multiplier(static_cast<std::size_t>(n), 1.0), offset(static_cast<std::size_t>(n), 0.0);
  multiplier.back() = -0.5;
  offset.back() = 0.3;
  model = with_coupling(std::move(model), coordinate, multiplier, offset);
  model.name += " coupled";
  return model;
}
}  // namespace

TEST_CASE("the runtime's algorithms do not allocate") {
  for (const auto& model : {ur5(), panda(), random_chain(12, 7), two_arm(), quadruped(true), floating_ur5(), coupled(panda()),
                            coupled(two_arm()), coupled(floating_ur5())}) {
    CAPTURE(model.name);
    const int n = model.dof();
    Data<double> data(model);
    Matrix6X<double> J(6, n), A_G(6, n);
    Matrix3X<double> J3(3, n);
    std::mt19937 rng(1);
    const VectorX<double> q = random_configuration(rng, model), qd = random_state(rng, n), qdd = random_state(rng, n);
    VectorX<double> q_next(model.nq());
    const int last_tip = static_cast<int>(model.tips.size()) - 1;
    Vec6<double> F = Vec6<double>::Ones();
    double sink = 0;
    CHECK(allocations_in([&] { sink += rnea(model, data, q, qd, qdd, F)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += crba(model, data, q)(0, 0); }) == 0);
    CHECK(allocations_in([&] { sink += nonlinear_effects(model, data, q, qd)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += gravity_vector(model, data, q)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += coriolis_vector(model, data, q, qd)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += coriolis_matrix(model, data, q, qd)(0, 0); }) == 0);
    CHECK(allocations_in([&] { sink += aba(model, data, q, qd, qdd, F)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += forward_dynamics(model, data, q, qd, qdd, F)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += forward_dynamics_ltl(model, data, q, qd, qdd, F, last_tip)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += aba(model, data, q, qd, qdd, F, last_tip)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += tip_pose(model, data, q, last_tip).p[0]; }) == 0);
    CHECK(allocations_in([&] { integrate(model, q, qd, 1e-3, q_next); sink += q_next[0]; }) == 0);
    CHECK(allocations_in([&] { sink += tip_wrench_torque(model, data, q, F)[0]; }) == 0);
    CHECK(allocations_in([&] { sink += regressor(model, data, q, qd, qdd)(0, 0); }) == 0);
    CHECK(allocations_in([&] { body_jacobian(model, data, q, J); sink += J(0, 0); }) == 0);
    CHECK(allocations_in([&] { space_jacobian(model, data, q, J); sink += J(0, 0); }) == 0);
    CHECK(allocations_in([&] { sink += kinetic_energy(model, data, q, qd) + potential_energy(model, data, q); }) == 0);
    CHECK(allocations_in([&] { sink += total_mass(model); }) == 0);
    CHECK(allocations_in([&] { center_of_mass_jacobian(model, data, q, J3); sink += J3(0, 0); }) == 0);
    CHECK(allocations_in([&] { centroidal_momentum_matrix(model, data, q, A_G); sink += A_G(0, 0); }) == 0);
    CHECK(allocations_in([&] { sink += centroidal_momentum_bias(model, data, q, qd)[0]; }) == 0);
    CHECK(allocations_in([&] { contact_jacobian(model, data, q, J3, last_tip); sink += J3(0, 0); }) == 0);
    CHECK(allocations_in([&] { sink += contact_jacobian_dot_times_qd(model, data, q, qd, last_tip)[0]; }) == 0);
    // Contacts at every tip (the room Data is made with), and one tip listed twice more: after the
    // warm-up call has grown Data's room, no allocation either.
    Eigen::VectorXi frames = Eigen::VectorXi::LinSpaced(last_tip + 1, 0, last_tip);
    Eigen::VectorXi more(last_tip + 3);
    more << frames, last_tip, last_tip;
    VectorX<double> qdd_c(n), lambda(3 * frames.size()), lambda_more(3 * more.size()), qd_plus(n);
    Mat6<double> L;
    const auto contacts = [&](const Eigen::VectorXi& list, VectorX<double>& forces, double baumgarte) {
      contact_forward_dynamics(model, data, q, qd, qdd, list, qdd_c, forces, baumgarte);
      sink += forces[0] + qdd_c[0];
    };
    CHECK(allocations_in([&] { contacts(frames, lambda, 0.0); }) == 0);
    CHECK(allocations_in([&] { contacts(frames, lambda, 5.0); }) == 0);
    CHECK(allocations_in([&] { contacts(more, lambda_more, 0.0); }) == 0);
    CHECK(allocations_in([&] { impulse_dynamics(model, data, q, qd, 0.5, frames, qd_plus, lambda); sink += lambda[0]; }) == 0);
    CHECK(allocations_in([&] { operational_space_inertia_inverse(model, data, q, last_tip, L); sink += L(0, 0); }) == 0);
    CHECK(allocations_in([&] { operational_space_inertia(model, data, q, last_tip, L); sink += L(0, 0); }) == 0);
    if (!model.floating && !model.coupled()) {
      ClosedForm<double> cf(model);
      std::vector<Transform<double>> T(static_cast<std::size_t>(n));
      CHECK(allocations_in([&] { sink += cf.inverse_dynamics(model, q, qd, qdd, T, F)[0]; }) == 0);
      CHECK(allocations_in([&] { sink += cf.mass_matrix(model, q, T)(0, 0); }) == 0);
    }
    // The calls are observable (not optimized away) and returned numbers.
    CHECK(std::isfinite(sink));
  }
}

TEST_CASE("the allocation counter sees an allocation") {
  static std::vector<double>* volatile kept = nullptr;  // observable, so the allocation stays
  CHECK(allocations_in([] {
          delete kept;
          kept = new std::vector<double>(100, 1.0);
        }) >= 3);
  delete kept;
}

TEST_CASE("the allocation counter sees Eigen's allocations, which do not go through operator new") {
  if (!EOMGEN_COUNT_MALLOC) return;  // under AddressSanitizer, operator new's alone
  static double* volatile escaped = nullptr;  // the matrix's storage escapes: its malloc stays
  volatile int size = 100;
  CHECK(allocations_in([&] {
          Eigen::VectorXd v = Eigen::VectorXd::Constant(size, 1.0);
          escaped = v.data();
        }) >= 3);
  CHECK(escaped != nullptr);
}
