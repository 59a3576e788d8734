// The closed-form Lagrangian engine: the notes' examples compared symbolically with the
// equations the notes print (or that are derived by hand in the comments), the trigonometric
// normal form, and every small robot in robots/ against the numeric runtime.
#include <doctest/doctest.h>

#include <filesystem>

#include "description/load.hpp"
#include "support/robot_files.hpp"
#include "support/properties.hpp"
#include "error.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/trig.hpp"
#include "model/to_runtime.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using GiNaC::ex;
namespace fs = std::filesystem;

namespace {
ex param(const model::Model& m, const std::string& name) {
  REQUIRE(m.parameter(name) != nullptr);
  return m.parameter(name)->symbol;
}
bool zero(const ex& e) { return e.expand().is_zero(); }
}  // namespace

TEST_CASE("trig normal form: products become sums of angles, sin^2 + cos^2 = 1") {
  const GiNaC::symbol a("a"), b("b");
  const std::vector<GiNaC::symbol> angles{a, b};
  using GiNaC::cos;
  using GiNaC::sin;
  CHECK(zero(symbolic::linearize_trig(cos(a) * cos(b) - sin(a) * sin(b), angles) - cos(a + b)));
  CHECK(zero(symbolic::linearize_trig(sin(a) * cos(b) + cos(a) * sin(b), angles) - sin(a + b)));
  CHECK(zero(symbolic::linearize_trig(pow(sin(b), 2) + pow(cos(b), 2), angles) - 1));
  CHECK(zero(symbolic::linearize_trig(cos(a) * cos(a + b) + sin(a) * sin(a + b), angles) - cos(b)));
  CHECK(zero(symbolic::linearize_trig(sin(b - a), angles) + sin(a - b)));  // canonical sign
}

TEST_CASE("the notes' example 2 (2R): M, c, g and tau are the printed expressions") {
  const model::Model m = load_robot("planar_2r");
  const auto eq = symbolic::derive_closed_form(m);
  const ex m1 = param(m, "m1"), m2 = param(m, "m2"), L1 = param(m, "L1"), L2 = param(m, "L2"), g = param(m, "g");
  const GiNaC::symbol t1 = eq.q[0], t2 = eq.q[1];
  const ex td1 = eq.qd[0], td2 = eq.qd[1], tdd1 = eq.qdd[0], tdd2 = eq.qdd[1];
  using GiNaC::cos;
  using GiNaC::sin;
  CHECK(zero(eq.M(0, 0) - (m1 * L1 * L1 + m2 * (L1 * L1 + 2 * L1 * L2 * cos(t2) + L2 * L2))));
  CHECK(zero(eq.M(0, 1) - m2 * (L1 * L2 * cos(t2) + L2 * L2)));
  CHECK(zero(eq.M(1, 0) - m2 * (L1 * L2 * cos(t2) + L2 * L2)));
  CHECK(zero(eq.M(1, 1) - m2 * L2 * L2));
  CHECK(zero(eq.c(0, 0) - (-m2 * L1 * L2 * sin(t2) * (2 * td1 * td2 + td2 * td2))));
  CHECK(zero(eq.c(1, 0) - m2 * L1 * L2 * td1 * td1 * sin(t2)));
  CHECK(zero(eq.g(0, 0) - ((m1 + m2) * L1 * g * cos(t1) + m2 * g * L2 * cos(t1 + t2))));
  CHECK(zero(eq.g(1, 0) - m2 * g * L2 * cos(t1 + t2)));
  CHECK(zero(eq.tau(0, 0) - ((m1 * L1 * L1 + m2 * (L1 * L1 + 2 * L1 * L2 * cos(t2) + L2 * L2)) * tdd1 +
                             m2 * (L1 * L2 * cos(t2) + L2 * L2) * tdd2 - m2 * L1 * L2 * sin(t2) * (2 * td1 * td2 + td2 * td2) +
                             (m1 + m2) * L1 * g * cos(t1) + m2 * g * L2 * cos(t1 + t2))));
  CHECK(zero(eq.tau(1, 0) - (m2 * (L1 * L2 * cos(t2) + L2 * L2) * tdd1 + m2 * L2 * L2 * tdd2 +
                             m2 * L1 * L2 * td1 * td1 * sin(t2) + m2 * g * L2 * cos(t1 + t2))));
  // Mdot - 2C is skew-symmetric, exactly.
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < 2; ++k) {
      const auto Mdot = [&](int a, int b) { return eq.M(a, b).diff(t1) * td1 + eq.M(a, b).diff(t2) * td2; };
      CHECK(zero(Mdot(r, k) - 2 * eq.C(r, k) + Mdot(k, r) - 2 * eq.C(k, r)));
    }
}

TEST_CASE("the notes' example 3 (RP) and example 4 (PPP): the hand-derived equations") {
  {
    // p1 = L1 (cos t, sin t), p2 = d (cos t, sin t), gravity -g y:
    //   tau = (m1 L1^2 + m2 d^2) tdd + 2 m2 d dd td + (m1 L1 + m2 d) g cos t
    //   f   = m2 ddd - m2 d td^2 + m2 g sin t
    const model::Model m = load_robot("planar_rp");
    const auto eq = symbolic::derive_closed_form(m);
    const ex m1 = param(m, "m1"), m2 = param(m, "m2"), L1 = param(m, "L1"), g = param(m, "g");
    const ex t = eq.q[0], d = eq.q[1], td = eq.qd[0], dd = eq.qd[1], tdd = eq.qdd[0], ddd = eq.qdd[1];
    CHECK(zero(eq.tau(0, 0) - ((m1 * L1 * L1 + m2 * d * d) * tdd + 2 * m2 * d * dd * td + (m1 * L1 + m2 * d) * g * GiNaC::cos(t))));
    CHECK(zero(eq.tau(1, 0) - (m2 * ddd - m2 * d * td * td + m2 * g * GiNaC::sin(t))));
  }
  {
    // Three orthogonal prismatic joints, z first: M = diag(m1 + m2 + m3, m2 + m3, m3), c = 0,
    // g = ((m1 + m2 + m3) g, 0, 0).
    const model::Model m = load_robot("cartesian_ppp");
    const auto eq = symbolic::derive_closed_form(m);
    const ex m1 = param(m, "m1"), m2 = param(m, "m2"), m3 = param(m, "m3"), g = param(m, "g");
    CHECK(zero(eq.M(0, 0) - (m1 + m2 + m3)));
    CHECK(zero(eq.M(1, 1) - (m2 + m3)));
    CHECK(zero(eq.M(2, 2) - m3));
    CHECK(zero(eq.M(0, 1)));
    CHECK(zero(eq.M(0, 2)));
    CHECK(zero(eq.M(1, 2)));
    for (int r = 0; r < 3; ++r) CHECK(zero(eq.c(r, 0)));
    CHECK(zero(eq.g(0, 0) - (m1 + m2 + m3) * g));
    CHECK(zero(eq.g(1, 0)));
    CHECK(zero(eq.g(2, 0)));
  }
}

TEST_CASE("the closed form of every robot of up to four joints equals the runtime's RNEA") {
  for (const std::string name : {"planar_2r", "planar_rp", "cartesian_ppp", "example1_1dof", "compound_body", "scara"}) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    const auto eq = symbolic::derive_closed_form(m);
    const Model<double> rt = model::to_runtime(m);
    Data<double> data(rt);
    const int n = m.dof();
    std::mt19937 rng(11);
    for (int s = 0; s < 5; ++s) {
      const testing::VecX q = testing::random_state(rng, n, M_PI), qd = testing::random_state(rng, n, 2),
                          qdd = testing::random_state(rng, n, 3);
      GiNaC::exmap at = m.defaults();
      for (int k = 0; k < n; ++k) at[eq.q[k]] = q[k], at[eq.qd[k]] = qd[k], at[eq.qdd[k]] = qdd[k];
      testing::MatX M(n, n);
      testing::VecX c(n), g(n), tau(n);
      for (int r = 0; r < n; ++r) {
        for (int k = 0; k < n; ++k) M(r, k) = model::evaluate(eq.M(r, k), at);
        c[r] = model::evaluate(eq.c(r, 0), at);
        g[r] = model::evaluate(eq.g(r, 0), at);
        tau[r] = model::evaluate(eq.tau(r, 0), at);
      }
      const testing::MatX M_rt = crba(rt, data, q);
      CHECK_CLOSE(M, M_rt, 1e-12);
      const testing::VecX c_rt = coriolis_vector(rt, data, q, qd);
      CHECK_CLOSE(c, c_rt, 1e-12);
      const testing::VecX g_rt = gravity_vector(rt, data, q);
      CHECK_CLOSE(g, g_rt, 1e-12);
      const testing::VecX tau_rt = rnea(rt, data, q, qd, qdd);
      CHECK_CLOSE(tau, tau_rt, 1e-12);
      const testing::VecX sum = M * qdd + c + g;
      CHECK_CLOSE(sum, tau, 1e-12);
      CHECK(model::evaluate(eq.K, at) == doctest::Approx(kinetic_energy(rt, data, q, qd)).epsilon(1e-12));
    }
  }
}

TEST_CASE("a six-joint closed form on request: the PUMA 560's M11 does not depend on q1") {
  // Terms that cancel in real arithmetic leave floating-point residues (1e-22 cos(2 q1)); the
  // engine drops them, and only them.
  const model::Model m = load_robot("puma560");
  CHECK_THROWS_AS(symbolic::derive_closed_form(m), ModelError);
  const auto eq = symbolic::derive_closed_form(m, true);
  for (int k = 0; k < 6; ++k) CHECK(!eq.M(0, k).has(eq.q[0]));
  CHECK(!eq.g(0, 0).has(eq.q[0]));
  const GiNaC::symbol x("x");
  CHECK(zero(symbolic::drop_float_noise(GiNaC::numeric(1.5) * x + GiNaC::numeric(1e-20) * GiNaC::cos(x) + ex(1) / 3) -
             (GiNaC::numeric(1.5) * x + ex(1) / 3)));
  // Per monomial: the noise beside terms that multiply what it multiplies goes, a small term of
  // another monomial stays (an inertia of 1e30 times qdd beside a gravity term of 4.7).
  const GiNaC::symbol qdd("qdd"), qd("qd");
  const ex big = GiNaC::numeric(1e30) * qdd * GiNaC::cos(x), small = GiNaC::numeric(4.7) * GiNaC::cos(x);
  CHECK(zero(symbolic::drop_float_noise_per_monomial(big + small + GiNaC::numeric(1e-3) * qdd * GiNaC::sin(2 * x)) - (big + small)));
  CHECK(zero(symbolic::drop_float_noise(big + small) - big));  // the whole sum's scale: the term is lost
  // What rounding leaves of an identity is noise of its own terms' size; anything exact, or larger, is not.
  const ex reference = big + small + GiNaC::numeric(0.5) * qd * qd;
  CHECK(symbolic::is_float_noise(GiNaC::numeric(1e-22) * qd * qd * GiNaC::sin(x), reference));
  CHECK(symbolic::is_float_noise(GiNaC::numeric(1e10) * qdd * GiNaC::sin(x), reference));
  CHECK(!symbolic::is_float_noise(GiNaC::numeric(1e-2) * qd * qd, reference));
  CHECK(!symbolic::is_float_noise(ex(1) / 3 * qd * qd, reference));
  CHECK(!symbolic::is_float_noise(GiNaC::numeric(1e-22) * x, reference));  // a monomial the reference does not have
  const std::string cmd = std::string(EOMGEN_CLI) + " print '" +
                          (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "puma560.yaml").string() +
                          "' --closed-form --only M > /dev/null";
  CHECK(std::system(cmd.c_str()) == 0);
}
