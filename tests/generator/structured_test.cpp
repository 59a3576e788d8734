// The structured form: the DAG's calculus on small cases, the structured equations equal to the
// closed form symbolically for the notes' examples, their own consistency (M = d2K/dqd2,
// Mdot - 2C skew) on every robot, and tau's size linear in the number of joints.
#include <doctest/doctest.h>

#include <Eigen/Core>

#include <filesystem>
#include <random>

#include "description/load.hpp"
#include "description/synthetic.hpp"
#include "description/yaml_description.hpp"
#include "eomgen/runtime.hpp"
#include "model/to_runtime.hpp"
#include "ir/routine.hpp"
#include "support/robot_files.hpp"
#include "support/symbolic_checks.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/structured.hpp"
#include "symbolic/trig.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using GiNaC::ex;
namespace fs = std::filesystem;

namespace {
/// Every fixed-base robot of robots/ (not robots/urdf/; under the sanitizers one of each kind,
/// testing::in_every_robot_loop), and a 9-joint chain with prismatic joints. The Lagrange
/// identities below are for true velocities: a floating base's are quasi-velocities
/// (tree_test.cpp and the generated headers' tests prove those robots).
std::vector<model::Model> every_robot() {
  std::vector<model::Model> models;
  for (const auto& e : fs::directory_iterator(fs::path(EOMGEN_SOURCE_DIR) / "robots"))
    if (e.path().extension() == ".yaml" && testing::in_every_robot_loop(e.path().stem().string())) {
      model::Model m = description::load(e.path().string());
      if (!m.floating_base) models.push_back(std::move(m));
    }
  models.push_back(description::parse_yaml(description::synthetic_chain_yaml(9, true), "chain9.yaml"));
  return models;
}
}  // namespace

TEST_CASE("DAG: hash-consing, folding, derivatives, gradients, time derivatives, substitution") {
  symbolic::Dag dag;
  const GiNaC::symbol q("q"), qd("qd"), qdd("qdd"), x("x"), y("y"), yd("yd"), ydd("ydd"), a("a");
  dag.add_joint(q, qd, qdd, true, "1");
  dag.add_joint(y, yd, ydd, false, "2");
  const ex s = dag.sin_leaf(0), c = dag.cos_leaf(0);
  // Folding: numbers, symbols and number * symbol are not nodes; the same definition is one node.
  CHECK(dag.node(0 * s + 1 * c).is_equal(c));
  CHECK(dag.node(-3 * s).is_equal(-3 * s));
  const ex t1 = dag.node(a * s * y);
  const ex t2 = dag.node(y * s * a);
  CHECK(t1.is_equal(t2));
  CHECK(dag.size() == 1);
  const ex t3 = dag.node(t1 * c + qd * qd);
  // Derivatives against the inlined expression.
  const ex inlined = dag.inline_all(t3);
  CHECK((inlined - (a * GiNaC::sin(q) * y * GiNaC::cos(q) + qd * qd)).expand().is_zero());
  const auto same = [&](const ex& on_dag, const ex& expected) {
    return (dag.inline_all(on_dag) - expected).expand().is_zero();
  };
  CHECK(same(dag.diff(t3, q), inlined.diff(q)));
  CHECK(same(dag.diff(t3, y), inlined.diff(y)));
  CHECK(same(dag.diff(t3, qd), 2 * qd));
  CHECK(dag.diff(t1, qd).is_zero());
  CHECK(same(dag.time_derivative(t3), inlined.diff(q) * qd + inlined.diff(y) * yd + inlined.diff(qd) * qdd));
  const std::vector<ex> grad = dag.gradient(t3, {q, qd, y, yd});
  CHECK(same(grad[0], inlined.diff(q)));
  CHECK(same(grad[1], inlined.diff(qd)));
  CHECK(same(grad[2], inlined.diff(y)));
  CHECK(grad[3].is_zero());
  const std::vector<ex> at_rest = dag.substitute({t3}, {{qd, 0}});
  CHECK(same(at_rest[0], a * GiNaC::sin(q) * y * GiNaC::cos(q)));
  // Numeric evaluation.
  const symbolic::Dag::Evaluator evaluate(dag, {t3, grad[0]});
  const std::vector<double> v = evaluate({{q, 0.3}, {qd, 2.0}, {y, 1.5}, {a, 0.5}});
  // Double arithmetic in the DAG's order against the same in C++'s: equal to round-off.
  CHECK(v[0] == doctest::Approx(0.5 * std::sin(0.3) * 1.5 * std::cos(0.3) + 4.0).epsilon(1e-14));
  CHECK(v[1] == doctest::Approx(0.5 * 1.5 * std::cos(0.6)).epsilon(1e-14));
}

TEST_CASE("DAG: a symbol of the description named like the DAG's own (t0, s1, c1) is another symbol") {
  symbolic::Dag dag;
  const GiNaC::symbol q("q"), qd("qd"), qdd("qdd"), a("a"), b("b");
  dag.add_joint(q, qd, qdd, true, "1");
  const ex t0 = dag.node(a * b * dag.sin_leaf(0));
  REQUIRE(GiNaC::ex_to<GiNaC::symbol>(t0).get_name() == "t0");
  // A parameter t0 and a coordinate c1 (a cosine leaf's name): each a definition of its own, and
  // the DAG's values where they are inlined.
  const GiNaC::symbol named_t0("t0"), named_c1("c1"), named_s1("s1");
  const ex own = dag.node(2 * t0 + qd), theirs = dag.node(2 * named_t0 + qd);
  CHECK(!own.is_equal(theirs));
  const ex leaf = dag.node(dag.cos_leaf(0) * a + b), other = dag.node(named_c1 * a + b);
  CHECK(!leaf.is_equal(other));
  CHECK(!dag.node(dag.sin_leaf(0) * b + a).is_equal(dag.node(named_s1 * b + a)));
  CHECK((dag.inline_all(theirs) - (2 * named_t0 + qd)).expand().is_zero());
  CHECK((dag.inline_all(own) - (2 * a * b * GiNaC::sin(q) + qd)).expand().is_zero());
  CHECK((dag.inline_all(other) - (named_c1 * a + b)).expand().is_zero());
}

TEST_CASE("the structured form equals the closed form symbolically for the notes' examples and small robots") {
  for (const std::string name : {"example1_1dof", "planar_2r", "planar_rp", "cartesian_ppp", "compound_body", "scara"}) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    const symbolic::Equations closed = symbolic::derive_closed_form(m);
    const symbolic::StructuredEquations s = symbolic::derive_structured(m);
    const auto equal = [&](const ex& structured, const ex& expected) {
      return eomgen::testing::zero_up_to_round_off(
          symbolic::linearize_trig(s.dag.inline_all(structured) - expected, closed.angles));
    };
    CHECK(equal(s.K, closed.K));
    CHECK(equal(s.P, closed.P));
    for (unsigned r = 0; r < static_cast<unsigned>(m.dof()); ++r) {
      CAPTURE(r);
      CHECK(equal(s.c(r, 0), closed.c(r, 0)));
      CHECK(equal(s.g(r, 0), closed.g(r, 0)));
      CHECK(equal(s.tau(r, 0), closed.tau(r, 0)));
      for (unsigned k = 0; k < static_cast<unsigned>(m.dof()); ++k) {
        CHECK(equal(s.M(r, k), closed.M(r, k)));
        CHECK(equal(s.C(r, k), closed.C(r, k)));
      }
    }
  }
}

TEST_CASE("structured form on every robot: M = d2K/dqd2 and Mdot - 2C skew, at random states") {
  for (const model::Model& m : every_robot()) {
    CAPTURE(m.name);
    symbolic::StructuredEquations s = symbolic::derive_structured(m);
    const auto n = static_cast<unsigned>(m.dof());
    std::vector<ex> outputs;
    for (unsigned r = 0; r < n; ++r) {
      const ex dK = s.dag.diff(s.K, s.qd[r]);
      for (unsigned k = 0; k < n; ++k) {
        outputs.push_back(s.M(r, k) - s.dag.diff(dK, s.qd[k]));
        outputs.push_back(s.dag.time_derivative(s.M(r, k)) - 2 * s.C(r, k));
      }
    }
    const symbolic::Dag::Evaluator evaluate(s.dag, outputs);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int sample = 0; sample < 5; ++sample) {
      GiNaC::exmap at = m.defaults();
      for (unsigned k = 0; k < n; ++k) at[s.q[k]] = u(rng), at[s.qd[k]] = u(rng);
      const std::vector<double> v = evaluate(at);
      for (unsigned r = 0; r < n; ++r)
        for (unsigned k = 0; k < n; ++k) {
          CHECK(std::abs(v[2 * (r * n + k)]) < 1e-9);                                    // M = d2K/dqd2
          CHECK(std::abs(v[2 * (r * n + k) + 1] + v[2 * (k * n + r) + 1]) < 1e-9);       // skew
        }
    }
  }
}

TEST_CASE("the Newton-Euler schedule on the DAG equals Lagrange's equations on every robot") {
  for (const model::Model& m : every_robot()) {
    CAPTURE(m.name);
    const symbolic::StructuredEquations s = symbolic::derive_structured(m);
    const auto n = static_cast<unsigned>(m.dof());
    std::vector<ex> outputs;
    for (unsigned r = 0; r < n; ++r) {
      outputs.push_back(s.tau_newton_euler(r, 0) - s.tau(r, 0));
      outputs.push_back(s.c_newton_euler(r, 0) - s.c(r, 0));
      outputs.push_back(s.g_newton_euler(r, 0) - s.g(r, 0));
      outputs.push_back(s.h_newton_euler(r, 0) - s.c(r, 0) - s.g(r, 0));
      outputs.push_back(s.tau(r, 0));
    }
    const symbolic::Dag::Evaluator evaluate(s.dag, outputs);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int sample = 0; sample < 5; ++sample) {
      GiNaC::exmap at = m.defaults();
      for (unsigned k = 0; k < n; ++k) at[s.q[k]] = u(rng), at[s.qd[k]] = u(rng), at[s.qdd[k]] = u(rng);
      const std::vector<double> v = evaluate(at);
      for (unsigned r = 0; r < n; ++r) {
        const double scale = std::max(1.0, std::abs(v[5 * r + 4]));
        for (unsigned k = 0; k < 4; ++k) CHECK(std::abs(v[5 * r + k]) < 1e-10 * scale);
      }
    }
  }
}

TEST_CASE("DAG: the Jacobian after vertex elimination equals forward mode on every robot, in fewer operations" * doctest::test_suite("long")) {
  // Newton-Euler's tau by (qd, q): forward mode (diff) against tangent_program's rows, lane by
  // lane, with and without elimination, one lane at a time and in groups of four.
  const std::vector<symbolic::Dag::TangentOptions> variants = {{false, 0, 1}, {true, 0, 1}, {true, 10, 1}, {true, 0, 4}, {true, 20, 4}};
  for (model::Model& m : every_robot()) {
    CAPTURE(m.name);
    symbolic::StructuredEquations s = symbolic::derive_structured(m);
    const auto n = static_cast<unsigned>(m.dof());
    std::vector<ex> ys;
    std::vector<GiNaC::symbol> xs;
    for (unsigned r = 0; r < n; ++r) ys.push_back(s.tau_newton_euler(r, 0));
    for (unsigned k = 0; k < n; ++k) xs.push_back(s.qd[k]);
    for (unsigned k = 0; k < n; ++k) xs.push_back(s.q[k]);
    std::vector<ex> outputs;
    for (const ex& y : ys)
      for (const auto& x : xs) outputs.push_back(s.dag.diff(y, x));
    std::vector<ir::OpCount> ops;
    for (const symbolic::Dag::TangentOptions& options : variants) {
      const symbolic::Dag::TangentProgram program = s.dag.tangent_program(ys, xs, options);
      // Lanes in joint order, each joint's velocity first; rows in whole groups, each no narrower
      // than what it adds in.
      for (unsigned k = 0; k < n; ++k) CHECK((program.lane[k] == 2 * k && program.lane[n + k] == 2 * k + 1));
      for (const auto& row : program.rows) {
        CHECK(row.width % options.group == 0);
        for (const auto& [c, source] : row.terms) CHECK(program.rows[static_cast<std::size_t>(source)].width <= row.width);
        for (const auto& [c, lane] : row.lanes) CHECK(lane < row.width);
      }
      const std::vector<std::vector<ex>> J = s.dag.jacobian(ys, xs, options);
      for (const auto& row : J) outputs.insert(outputs.end(), row.begin(), row.end());
      std::vector<ir::Output> entries;
      for (unsigned r = 0; r < n; ++r) entries.push_back(ir::matrix_output("J" + std::to_string(r), GiNaC::matrix(1, 2 * n, GiNaC::lst(J[r].begin(), J[r].end()))));
      ops.push_back(ir::make_routine(s.dag, "jacobian", std::move(entries)).ops());
    }
    const std::size_t block = static_cast<std::size_t>(n) * 2 * n;
    const symbolic::Dag::Evaluator evaluate(s.dag, outputs);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int sample = 0; sample < 3; ++sample) {
      GiNaC::exmap at = m.defaults();
      for (unsigned k = 0; k < n; ++k) at[s.q[k]] = u(rng), at[s.qd[k]] = u(rng), at[s.qdd[k]] = u(rng);
      const std::vector<double> v = evaluate(at);
      double scale = 1;
      for (std::size_t i = 0; i < block; ++i) scale = std::max(scale, std::abs(v[i]));
      for (std::size_t variant = 1; variant <= variants.size(); ++variant)
        for (std::size_t i = 0; i < block; ++i) CHECK(std::abs(v[variant * block + i] - v[i]) < 1e-12 * scale);
    }
    // Elimination pays on the 7-joint arms (the greedy order can cost a few operations on a
    // small robot: the header takes the cheapest variant).
    const auto total = [&](std::size_t k) { return ops[k].total(); };
    MESSAGE(m.name << ": forward mode " << total(0) << ", eliminated " << total(1) << " and " << total(2) << " operations");
    if (m.name == "panda" || m.name == "iiwa14") CHECK(std::min(total(1), total(2)) < 0.9 * total(0));
  }
}

TEST_CASE("DAG: tau's rows in (1, qdd) are h and M's columns, and narrowed, M's upper triangle") {
  // tangent_program's rows run in doubles (coefficients evaluated on the DAG) against h and
  // d tau/d qdd by diff, with and without elimination, whole and narrowed to lanes 0 .. k + 1 of
  // tau_k.
  for (model::Model& m : every_robot()) {
    CAPTURE(m.name);
    symbolic::StructuredEquations s = symbolic::derive_structured(m);
    const auto n = static_cast<unsigned>(s.qdd.size());
    std::vector<ex> ys;
    for (unsigned r = 0; r < n; ++r) ys.push_back(s.tau_newton_euler(r, 0));
    // tau is quadratic in qd where c is not zero: not affine.
    bool coriolis = false;
    for (unsigned r = 0; r < n; ++r) coriolis = coriolis || !s.c_newton_euler(r, 0).is_zero();
    if (coriolis) CHECK_THROWS_AS(s.dag.tangent_program(ys, s.qd, {true, 0, 4, true}), std::invalid_argument);
    std::vector<ex> reference;  // h, then M row-major
    for (unsigned r = 0; r < n; ++r) reference.push_back(s.h_newton_euler(r, 0));
    for (unsigned r = 0; r < n; ++r)
      for (unsigned k = 0; k < n; ++k) reference.push_back(s.dag.diff(ys[r], s.qdd[k]));
    std::vector<symbolic::Dag::TangentProgram> programs;
    for (const bool eliminate : {false, true}) {
      for (const bool narrowed : {false, true}) {
        symbolic::Dag::TangentProgram program = s.dag.tangent_program(ys, s.qdd, {eliminate, 0, 4, true});
        for (unsigned k = 0; k < n; ++k) CHECK(program.lane[k] == k + 1);
        if (narrowed) {
          std::vector<unsigned> lanes;
          for (unsigned k = 0; k < n; ++k) lanes.push_back(k + 2);
          program.narrow(lanes, 4);
        }
        programs.push_back(std::move(program));
      }
    }
    std::vector<ex> outputs = reference;
    for (const auto& program : programs)
      for (const auto& row : program.rows) {
        for (const auto& term : row.terms) outputs.push_back(term.first);
        for (const auto& lane : row.lanes) outputs.push_back(lane.first);
      }
    const symbolic::Dag::Evaluator evaluate(s.dag, outputs);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int sample = 0; sample < 3; ++sample) {
      GiNaC::exmap at = m.defaults();
      for (unsigned k = 0; k < s.q.size(); ++k) at[s.q[k]] = u(rng);
      for (unsigned k = 0; k < n; ++k) at[s.qd[k]] = u(rng), at[s.qdd[k]] = u(rng);
      const std::vector<double> v = evaluate(at);
      double scale = 1;
      for (std::size_t i = 0; i < reference.size(); ++i) scale = std::max(scale, std::abs(v[i]));
      std::size_t next = reference.size();
      for (std::size_t p = 0; p < programs.size(); ++p) {
        const auto& program = programs[p];
        const bool narrowed = p % 2 == 1;
        std::vector<std::vector<double>> lanes;
        for (const auto& row : program.rows) {
          std::vector<double> x(row.width, 0.0);
          for (const auto& [c, source] : row.terms) {
            const double coefficient = v[next++];
            const std::vector<double>& from = lanes[static_cast<std::size_t>(source)];
            for (std::size_t l = 0; l < std::min(x.size(), from.size()); ++l) x[l] += coefficient * from[l];
          }
          for (const auto& [c, lane] : row.lanes) x.at(lane) += v[next++];
          lanes.push_back(std::move(x));
        }
        for (unsigned k = 0; k < n; ++k) {
          CAPTURE(k);
          const int row = program.outputs[k];
          const std::vector<double> none;
          const std::vector<double>& x = row < 0 ? none : lanes[static_cast<std::size_t>(row)];
          const auto lane = [&](unsigned l) { return l < x.size() ? x[l] : 0.0; };
          if (narrowed) CHECK(x.size() <= (k + 2 + 3) / 4 * 4);
          CHECK(std::abs(lane(0) - v[k]) < 1e-12 * scale);
          for (unsigned r = 0; r < n; ++r)
            if (!narrowed || r <= k) CHECK(std::abs(lane(r + 1) - v[n + n * k + r]) < 1e-12 * scale);
        }
      }
    }
    // Narrowing drops lanes on the 7-joint arms.
    const auto lanes_of = [](const symbolic::Dag::TangentProgram& program) {
      unsigned total = 0;
      for (const auto& row : program.rows) total += row.width;
      return total;
    };
    MESSAGE(m.name << ": row lanes " << lanes_of(programs[2]) << ", narrowed " << lanes_of(programs[3]));
    if (m.name == "panda" || m.name == "iiwa14") CHECK(lanes_of(programs[3]) < 0.9 * lanes_of(programs[2]));
  }
}

TEST_CASE("Lagrange's equations on the DAG are O(n): tau's nodes grow linearly with the chain" * doctest::test_suite("long")) {
  const auto tau_nodes = [](int n) {
    const model::Model m = description::parse_yaml(description::synthetic_chain_yaml(n), "chain.yaml");
    const symbolic::StructuredEquations s = symbolic::derive_structured(m);
    std::vector<ex> tau;
    for (unsigned r = 0; r < static_cast<unsigned>(n); ++r) tau.push_back(s.tau(r, 0));
    return static_cast<double>(s.dag.reachable(tau).size());
  };
  const double n5 = tau_nodes(5), n10 = tau_nodes(10), n20 = tau_nodes(20);
  MESSAGE("tau nodes: n=5 " << n5 << ", n=10 " << n10 << ", n=20 " << n20);
  // Linear growth: the nodes added per joint stay constant (within 20%) from 5 to 20 joints.
  CHECK((n20 - n10) / 10 < 1.2 * (n10 - n5) / 5);
}

// In the suite "long": the g++ build only (tests/CMakeLists.txt, generator_long).
TEST_CASE("the structured form takes any number of joints: a 100-joint chain's M and h = c + g are the runtime's" *
          doctest::test_suite("long")) {
  // Past 64 joints, the DAG's dependency sets leave the words they hold in place for the heap.
  symbolic::DependencySet d;
  d.set(3);
  CHECK(d.count() == 1);
  d.set(300);
  CHECK(d.test(3));
  CHECK(d.test(300));
  CHECK(!d.test(299));
  CHECK(!d.test(100000));
  CHECK(d.count() == 2);
  symbolic::DependencySet small;
  small.set(3);
  CHECK((d & small).count() == 1);
  CHECK((small & d).count() == 1);
  CHECK((small | d).test(300));
  symbolic::DependencySet far;
  far.set(301);
  CHECK((d & far).none());

  const int n = 100;
  const model::Model m = description::parse_yaml(description::synthetic_chain_yaml(n, true), "chain100.yaml");
  REQUIRE(m.dof() == n);
  const symbolic::StructuredEquations eq = symbolic::derive_structured(m);
  std::vector<ex> outputs;
  for (unsigned r = 0; r < static_cast<unsigned>(n); ++r) {
    outputs.push_back(eq.c(r, 0) + eq.g(r, 0));
    for (unsigned k = 0; k < static_cast<unsigned>(n); ++k) outputs.push_back(eq.M(r, k));
  }
  const symbolic::Dag::Evaluator evaluate(eq.dag, outputs);
  const eomgen::Model<double> rt = model::to_runtime(m);
  eomgen::Data<double> data(rt);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int s = 0; s < 3; ++s) {
    Eigen::VectorXd q(n), qd(n);
    GiNaC::exmap at = m.defaults();
    for (int k = 0; k < n; ++k) {
      q[k] = u(rng), qd[k] = u(rng);
      at[eq.q[static_cast<std::size_t>(k)]] = q[k];
      at[eq.qd[static_cast<std::size_t>(k)]] = qd[k];
    }
    const std::vector<double> v = evaluate(at);
    const Eigen::MatrixXd M = eomgen::crba(rt, data, q);
    const Eigen::VectorXd h = eomgen::rnea(rt, data, q, qd, Eigen::VectorXd::Zero(n));
    Eigen::MatrixXd M_dag(n, n);
    Eigen::VectorXd h_dag(n);
    for (int r = 0; r < n; ++r) {
      h_dag[r] = v[static_cast<std::size_t>(r * (n + 1))];
      for (int k = 0; k < n; ++k) M_dag(r, k) = v[static_cast<std::size_t>(r * (n + 1) + 1 + k)];
    }
    CHECK((M_dag - M).norm() <= 1e-10 * M.norm());
    CHECK((h_dag - h).norm() <= 1e-10 * h.norm());
  }
}
