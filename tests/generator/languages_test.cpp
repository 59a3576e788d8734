// eomgen generate --lang c|python|matlab: the C99 header compiled with gcc -std=c99 -Wall -Wextra
// -Wpedantic -Werror, the Python module run by Debian's python3 with NumPy and the MATLAB class by
// GNU Octave (octave-cli), each on 100 seeded
// random states of a chain with symbolic parameters, one with friction, a tree and a floating base,
// and of three robots with coupled joints (a gripper, a tree, a floating base), against the
// runtime: M, tau, qdd, g, c, K, the tip pose and J_b^T F. With --regressor, each language's
// regressor, base regressor and parameters on 10 states of a chain with symbolic parameters, the
// PUMA 560 (armature, viscous and Coulomb friction) and a floating base, with hostile names for
// the parameters' names: Y against the runtime's torque of each unit pi, Y_b against Y's columns,
// Y pi and Y_b beta against the language's own inverse_dynamics and the runtime's, and
// Y_b base_parameters(pi) against the runtime for a random, non-physical pi.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "emit/backend.hpp"
#include "eomgen/runtime.hpp"
#include "generator/coupled_models.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/header_check_detail.hpp"
#include "support/regressor_check.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

namespace {

using eomgen::testing::Mat;
using eomgen::testing::Vec;

struct State {
  Vec q, qd, qdd, tau;
};

std::vector<State> random_states(const eomgen::model::Model& m, int count) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<State> out;
  for (int s = 0; s < count; ++s) {
    State x{Vec(m.nq()), Vec(m.nv()), Vec(m.nv()), Vec(m.nv())};
    for (int k = 0; k < m.nq(); ++k) x.q[k] = u(rng);
    if (m.floating_base) x.q.segment<4>(3).normalize();
    for (int k = 0; k < m.nv(); ++k) x.qd[k] = u(rng), x.qdd[k] = u(rng), x.tau[k] = 5 * u(rng);
    out.push_back(x);
  }
  return out;
}

/// The states as lines of q, qd, qdd, tau.
std::string states_text(const std::vector<State>& states) {
  std::ostringstream out;
  out.precision(17);
  for (const State& s : states) {
    for (const Vec* v : {&s.q, &s.qd, &s.qdd, &s.tau})
      for (Eigen::Index k = 0; k < v->size(); ++k) out << (*v)[k] << ' ';
    out << '\n';
  }
  return out.str();
}

/// What each driver prints per state, in order: M (nv x nv, row-major), tau, qdd (when forward
/// dynamics is defined), g, c, K, the tip pose (4 x 4, row-major) and J_b^T F for F = (1, ..., 6).
std::vector<double> expected(const eomgen::model::Model& m, const State& s) {
  const eomgen::Model<double> rt = eomgen::model::to_runtime(m);
  eomgen::Data<double> data(rt);
  const eomgen::testing::detail::Friction friction = eomgen::testing::detail::friction_of(m);
  std::vector<double> out;
  const auto add = [&](const Mat& x) {
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      for (Eigen::Index k = 0; k < x.cols(); ++k) out.push_back(x(r, k));
  };
  add(eomgen::crba(rt, data, s.q));
  add(eomgen::rnea(rt, data, s.q, s.qd, s.qdd) + friction(s.qd));
  add(eomgen::aba(rt, data, s.q, s.qd, s.tau - friction(s.qd)));
  add(eomgen::gravity_vector(rt, data, s.q));
  add(eomgen::coriolis_vector(rt, data, s.q, s.qd));
  out.push_back(eomgen::kinetic_energy(rt, data, s.q, s.qd));
  add(eomgen::tip_pose(rt, data, s.q).matrix());
  Vec F(6);
  F << 1, 2, 3, 4, 5, 6;
  add(eomgen::tip_wrench_torque(rt, data, s.q, F, 0));
  return out;
}

std::vector<std::vector<double>> parse(const std::string& text) {
  std::vector<std::vector<double>> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::vector<double> row;
    double x = 0;
    while (in >> x) row.push_back(x);
    out.push_back(row);
  }
  return out;
}

/// Each state's printed values against the runtime's, entry by entry relative to the largest.
void compare(const eomgen::model::Model& m, const std::vector<State>& states, const std::string& output) {
  const std::vector<std::vector<double>> rows = parse(output);
  REQUIRE(rows.size() == states.size());
  double worst = 0;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const std::vector<double> want = expected(m, states[s]);
    REQUIRE(rows[s].size() == want.size());
    const Eigen::Map<const Vec> a(rows[s].data(), static_cast<Eigen::Index>(want.size())),
        b(want.data(), static_cast<Eigen::Index>(want.size()));
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff()));
  }
  MESSAGE(m.name << ": worst error " << worst);
  CHECK(worst < 1e-10);
}

#if EOMGEN_TESTS_SANITIZED
// Under the sanitizers, which look for memory errors in the emitter, one robot of each kind:
// symbolic parameters, a tree, a floating base, coupled joints.
const std::vector<std::string> robots = {"planar_2r", "torso_two_arms", "ur5_floating", "panda_gripper"};
#else
const std::vector<std::string> robots = {"planar_2r", "puma560", "torso_two_arms", "ur5_floating",
                                          // with coupled joints (generator/coupled_models.hpp)
                                          "panda_gripper", "torso_coupled", "ur5_floating_coupled"};
#endif

eomgen::model::Model load(const std::string& name) {
  for (const eomgen::testing::CoupledCase& c : eomgen::testing::coupled_cases())
    if (c.name == name) return c.coupled;
  return eomgen::description::load(std::string(EOMGEN_SOURCE_DIR) + "/robots/" + name + ".yaml");
}

std::string generated(const eomgen::model::Model& m, const std::string& name, const std::string& language) {
  eomgen::emit::HeaderOptions options;
  options.name = name;
  options.source = "robots/" + name + ".yaml";
  return eomgen::emit::generate(m, options, eomgen::emit::backend(language)).text;
}

// ---- N states at once (Python, MATLAB) ----------------------------------------------------------

/// A function of the file as the batched drivers call it: its inputs' names, its frames (0: not
/// per frame) and the number of its results.
struct Callable {
  std::string name;
  std::vector<std::string> inputs;
  std::size_t frames = 0;
  std::size_t results = 1;
};

/// The file of `language` and the functions it defines (those the model does not, left out).
std::pair<std::string, std::vector<Callable>> generated_callables(const eomgen::model::Model& m, const std::string& name,
                                                                  const std::string& language) {
  eomgen::emit::HeaderOptions options;
  options.name = name;
  options.source = "robots/" + name + ".yaml";
  const eomgen::emit::Backend& backend = eomgen::emit::backend(language);
  const eomgen::emit::Unit unit = eomgen::emit::prepare(m, options, backend);
  std::vector<Callable> functions;
  for (const eomgen::ir::HeaderFunction& f : unit.functions) {
    if (f.routines.empty()) continue;
    Callable c{f.signature->name, {}, f.signature->per_frame ? f.routines.size() : 0, f.signature->results.size()};
    for (const eomgen::ir::Input in : f.signature->inputs) c.inputs.emplace_back(eomgen::ir::name(in));
    functions.push_back(c);
  }
  return {backend.text(unit), functions};
}

/// Two drivers' lines of numbers (one state's results per line) the same to `tolerance`, each
/// entry relative to its line's largest (at least 1).
void compare_lines(const std::string& a, const std::string& b, double tolerance) {
  const std::vector<std::vector<double>> x = parse(a), y = parse(b);
  REQUIRE(x.size() == y.size());
  double worst = 0;
  for (std::size_t s = 0; s < x.size(); ++s) {
    REQUIRE(x[s].size() == y[s].size());
    double largest = 1;
    for (const double v : y[s]) largest = std::max(largest, std::abs(v));
    for (std::size_t k = 0; k < x[s].size(); ++k) worst = std::max(worst, std::abs(x[s][k] - y[s][k]) / largest);
  }
  MESSAGE("N states at once against one at a time: worst error " << worst);
  CHECK(worst < tolerance);
}

/// A driver's lines "function frame error": every function on N states at once, each state's
/// results against the function's on that state alone (inf for a result of the wrong shape).
void check_batched(const std::vector<Callable>& functions, const std::string& text) {
  std::size_t expected = 0;
  for (const Callable& c : functions) expected += std::max<std::size_t>(c.frames, 1);
  std::istringstream in(text);
  std::size_t lines = 0;
  for (std::string function, frame, error; in >> function >> frame >> error; ++lines) {
    CAPTURE(function);
    CAPTURE(frame);
    CHECK(std::stod(error) < 1e-12);
  }
  CHECK(lines == expected);
}

// ---- --regressor ------------------------------------------------------------------------------

/// What the regressor drivers are checked against: the routines the outputs print (the columns
/// Y_b keeps, the names), the runtime with each unit pi (Y's columns) and with a random pi.
struct RegressorReference {
  eomgen::emit::RegressorRoutines routines;
  int P = 0, B = 0;
  Vec pi;        // the description's
  Vec pi_random;  // non-physical: each entry in [-1, 1]
  std::vector<std::string> names;  // P standard, then B base
};

RegressorReference regressor_reference(const eomgen::model::Model& m) {
  RegressorReference r{eomgen::emit::regressor_routines(m), 0, 0, {}, {}, {}};
  r.P = static_cast<int>(r.routines.pi.size());
  r.B = static_cast<int>(r.routines.beta.size());
  r.pi.resize(r.P);
  r.pi_random.resize(r.P);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int c = 0; c < r.P; ++c) {
    r.pi[c] = eomgen::model::evaluate(r.routines.regressor.parameters[static_cast<std::size_t>(c)].value, m.defaults());
    r.pi_random[c] = u(rng);
  }
  for (const auto& p : r.routines.regressor.parameters) r.names.push_back(p.name.raw());
  for (const auto& name : r.routines.base.names) r.names.push_back(name.raw());
  return r;
}

/// The runtime's torque with friction for `pi` (support/regressor_check.hpp) at each state.
std::vector<Vec> runtime_torques(const eomgen::model::Model& m, const RegressorReference& r, const Vec& pi, const std::vector<State>& states) {
  std::vector<const char*> names;
  for (int c = 0; c < r.P; ++c) names.push_back(r.names[static_cast<std::size_t>(c)].c_str());
  eomgen::testing::RuntimeWithPi rt = eomgen::testing::runtime_with(m, names.data(), r.P, pi);
  eomgen::Data<double> data(rt.rt);
  std::vector<Vec> out;
  for (const State& s : states) out.push_back(eomgen::testing::runtime_torque(rt, data, s.q, s.qd, s.qdd));
  return out;
}

/// The largest |a - b| relative to b's largest entry (at least 1).
double error(const Mat& a, const Mat& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

/// A driver's output: per state a line of Y (nv x P, row-major), Y_b (nv x B, row-major) and its
/// own inverse_dynamics; a line of standard_parameters(), base_parameters() and
/// base_parameters(pi_random); then the P standard and the B base parameters' names, one a line.
void compare_regressor(const eomgen::model::Model& m, const RegressorReference& r, const std::vector<State>& states,
                       const std::string& output) {
  std::vector<std::string> lines;
  std::istringstream text(output);
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  const std::size_t n = states.size();
  REQUIRE(lines.size() == n + 1 + r.names.size());
  const auto numbers = [&](std::size_t line) {
    std::vector<double> out;
    std::istringstream in(lines[line]);
    for (double x = 0; in >> x;) out.push_back(x);
    return out;
  };
  const Eigen::Index nv = m.nv(), P = r.P, B = r.B;
  // The parameters: pi, beta and beta of pi_random, against the same numbers of the routines.
  const std::vector<double> params = numbers(n);
  REQUIRE(params.size() == static_cast<std::size_t>(P + 2 * B));
  const Eigen::Map<const Vec> pi(params.data(), P), beta(params.data() + P, B), beta_random(params.data() + P + B, B);
  const Eigen::MatrixXd K = eomgen::symbolic::numeric_K(r.routines.base, m);
  const double parameters_error = std::max({error(pi, r.pi), error(beta, K * r.pi), error(beta_random, K * r.pi_random)});
  // Y's columns: the runtime's torque for each unit pi; Y pi and Y_b beta the torques.
  std::vector<std::vector<Vec>> columns;
  for (Eigen::Index c = 0; c < P; ++c) columns.push_back(runtime_torques(m, r, Vec::Unit(P, c), states));
  const std::vector<Vec> tau = runtime_torques(m, r, r.pi, states), tau_random = runtime_torques(m, r, r.pi_random, states);
  double Y_error = 0, Yb_error = 0, tau_error = 0, random_error = 0;
  for (std::size_t s = 0; s < n; ++s) {
    const std::vector<double> x = numbers(s);
    REQUIRE(x.size() == static_cast<std::size_t>(nv * (P + B + 1)));
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Y(x.data(), nv, P), Yb(x.data() + nv * P, nv, B);
    const Eigen::Map<const Vec> own(x.data() + nv * (P + B), nv);
    Mat Y_runtime(nv, P), Yb_runtime(nv, B);
    for (Eigen::Index c = 0; c < P; ++c) Y_runtime.col(c) = columns[static_cast<std::size_t>(c)][s];
    for (Eigen::Index k = 0; k < B; ++k) Yb_runtime.col(k) = Y_runtime.col(r.routines.base.independent[static_cast<std::size_t>(k)]);
    Y_error = std::max(Y_error, error(Y, Y_runtime));
    Yb_error = std::max(Yb_error, error(Yb, Yb_runtime));
    tau_error = std::max({tau_error, error(Yb * beta, own), error(Yb * beta, tau[s]), error(Y * pi, tau[s]), error(own, tau[s])});
    random_error = std::max(random_error, error(Yb * beta_random, tau_random[s]));
  }
  MESSAGE(m.name << " (P = " << P << ", B = " << B << "): Y " << Y_error << ", Y_b " << Yb_error << ", Y_b beta and Y pi " << tau_error
                 << ", Y_b K pi_random " << random_error << ", pi and beta " << parameters_error);
  CHECK(Y_error < 1e-10);
  CHECK(Yb_error < 1e-10);
  CHECK(tau_error < 1e-10);
  CHECK(random_error < 1e-10);
  CHECK(parameters_error < 1e-12);
  for (std::size_t k = 0; k < r.names.size(); ++k) CHECK(lines[n + 1 + k] == r.names[k]);
}

/// The regressor's robots: symbolic parameters, friction and armature, a floating base; the
/// links and joints renamed with what each language must escape in a string, as the names of pi
/// and beta carry them.
std::vector<eomgen::model::Model> regressor_robots() {
  std::vector<eomgen::model::Model> out;
#if EOMGEN_TESTS_SANITIZED
  const std::vector<const char*> names = {"puma560"};  // friction and armature: every kind of column
#else
  const std::vector<const char*> names = {"planar_2r", "puma560", "ur5_floating"};
#endif
  for (const char* name : names) {
    eomgen::model::Model m = load(name);
    for (std::size_t k = 0; k < m.joints.size(); ++k) {
      m.joints[k].name = "j" + std::to_string(k) + " \"'%s\\n */ ]] $(x) {}";
      m.joints[k].link_name = "link" + std::to_string(k) + " \"\"\" '' %d \\ // %}";
    }
    out.push_back(m);
  }
  return out;
}

std::string generated_regressor(const eomgen::model::Model& m, const std::string& language) {
  eomgen::emit::HeaderOptions options;
  options.name = m.name;
  options.source = "robots/" + m.name + ".yaml";
  options.regressor = true;
  return eomgen::emit::generate(m, options, eomgen::emit::backend(language)).text;
}

/// A list of the numbers with `open` and `close` around it.
std::string literal_list(const Vec& x, const std::string& open, const std::string& close) {
  std::ostringstream out;
  out.precision(17);
  out << open;
  for (Eigen::Index k = 0; k < x.size(); ++k) out << (k ? ", " : "") << x[k];
  out << close;
  return out.str();
}

}  // namespace

TEST_CASE("--lang c: the C99 header compiles with -Wall -Wextra -Wpedantic -Werror and equals the runtime on 100 states" * eomgen::testing::external_programs_only) {
  const eomgen::testing::Scratch scratch;
  for (const std::string& name : robots) {
    CAPTURE(name);
    const eomgen::model::Model m = load(name);
    scratch.write(name + ".h", generated(m, name, "c"));
    const std::vector<State> states = random_states(m, 100);
    const std::string in = scratch.write(name + ".states", states_text(states));
    const int nq = m.nq(), nv = m.nv();
    std::string driver = "#include <stdio.h>\n#include \"" + name + ".h\"\n";
    driver += "static void put(const double* x, int n) { for (int k = 0; k < n; ++k) printf(\"%.17g \", x[k]); }\n";
    driver += "int main(void) {\n  double q[" + std::to_string(nq) + "], qd[" + std::to_string(nv) + "], qdd[" + std::to_string(nv) +
              "], tau[" + std::to_string(nv) + "];\n";
    driver += "  double M[" + std::to_string(nv * nv) + "], t[" + std::to_string(nv) + "], T[16], F[6] = {1, 2, 3, 4, 5, 6};\n";
    driver += "  for (;;) {\n    int k;\n";
    driver += "    for (k = 0; k < " + std::to_string(nq) + "; ++k) if (scanf(\"%lf\", &q[k]) != 1) return 0;\n";
    for (const char* v : {"qd", "qdd", "tau"})
      driver += "    for (k = 0; k < " + std::to_string(nv) + "; ++k) if (scanf(\"%lf\", &" + v + "[k]) != 1) return 1;\n";
    driver += "    " + name + "_mass_matrix(q, NULL, M); put(M, " + std::to_string(nv * nv) + ");\n";
    driver += "    " + name + "_inverse_dynamics(q, qd, qdd, NULL, t); put(t, " + std::to_string(nv) + ");\n";
    driver += "    " + name + "_forward_dynamics(q, qd, tau, NULL, t); put(t, " + std::to_string(nv) + ");\n";
    driver += "    " + name + "_gravity_vector(q, NULL, t); put(t, " + std::to_string(nv) + ");\n";
    driver += "    " + name + "_coriolis_vector(q, qd, NULL, t); put(t, " + std::to_string(nv) + ");\n";
    driver += "    printf(\"%.17g \", " + name + "_kinetic_energy(q, qd, NULL));\n";
    driver += "    if (" + name + "_tip_pose(q, 0, NULL, T) != 0) return 2;\n    put(T, 16);\n";
    driver += "    if (" + name + "_tip_wrench_torque(q, F, 0, NULL, t) != 0) return 2;\n    put(t, " + std::to_string(nv) + ");\n";
    driver += "    if (" + name + "_tip_pose(q, " + std::to_string(m.tips.size()) + ", NULL, T) != -1) return 3;\n";
    driver += "    printf(\"\\n\");\n  }\n}\n";
    const std::string source = scratch.write(name + "_driver.c", driver);
    const std::string exe = (scratch.dir / (name + "_driver")).string(), out = (scratch.dir / (name + ".out")).string();
    REQUIRE(eomgen::testing::run("gcc -std=c99 -Wall -Wextra -Wpedantic -Werror -O1 -I'" + scratch.dir.string() + "' '" + source +
                                 "' -lm -o '" + exe + "'") == 0);
    REQUIRE(eomgen::testing::run("'" + exe + "' <'" + in + "' >'" + out + "'") == 0);
    compare(m, states, eomgen::testing::read_text(out));
  }
}

TEST_CASE("--lang python: the NumPy module equals the runtime on 100 states, one at a time and all at once, and says what is wrong with an input" * eomgen::testing::external_programs_only) {
  const eomgen::testing::Scratch scratch;
  for (const std::string& name : robots) {
    CAPTURE(name);
    const eomgen::model::Model m = load(name);
    const auto [text, functions] = generated_callables(m, name, "python");
    scratch.write(name + ".py", text);
    const std::vector<State> states = random_states(m, 100);
    const std::string in = scratch.write(name + ".states", states_text(states));
    const std::string nq = std::to_string(m.nq()), nv = std::to_string(m.nv());
    std::string driver = "import sys\nimport numpy as np\nsys.path.insert(0, sys.argv[1])\nimport " + name + " as r\n";
    driver += "F = np.array([1.0, 2, 3, 4, 5, 6])\n";
    driver += "for row in np.atleast_2d(np.loadtxt(sys.argv[2])):\n";
    driver += "    q, qd, qdd, tau = row[:" + nq + "], row[" + nq + ":" + nq + "+" + nv + "], row[" + nq + "+" + nv + ":" + nq + "+2*" + nv +
              "], row[" + nq + "+2*" + nv + ":]\n";
    driver += "    out = [r.mass_matrix(q).ravel(), r.inverse_dynamics(q, qd, qdd), r.forward_dynamics(q, qd, tau), r.gravity_vector(q),\n"
              "           r.coriolis_vector(q, qd), [r.kinetic_energy(q, qd)], r.tip_pose(q, 0).ravel(), r.tip_wrench_torque(q, F, 0)]\n";
    driver += "    print(' '.join(repr(float(x)) for x in np.concatenate(out)))\n";
    // All the states at once: (N, nq) and (N, nv) arrays, F one vector for every state; the
    // results' rows printed as above. Then every function on all of them (F_tip an (N, 6) array)
    // against its calls one state at a time, in blocks.
    driver += "X = np.atleast_2d(np.loadtxt(sys.argv[2]))\nN = len(X)\n";
    driver += "batch = {'q': X[:, :" + nq + "], 'qd': X[:, " + nq + ":" + nq + "+" + nv + "], 'qdd': X[:, " + nq + "+" + nv + ":" + nq + "+2*" + nv +
              "], 'tau': X[:, " + nq + "+2*" + nv + ":], 'F_tip': np.outer(1 + np.arange(N) / N, F)}\n";
    driver += "Q, QD, QDD, TAU = batch['q'], batch['qd'], batch['qdd'], batch['tau']\n";
    driver += "rows = [r.mass_matrix(Q).reshape(N, -1), r.inverse_dynamics(Q, QD, QDD), r.forward_dynamics(Q, QD, TAU), r.gravity_vector(Q),\n"
              "        r.coriolis_vector(Q, QD), r.kinetic_energy(Q, QD)[:, None], r.tip_pose(Q, 0).reshape(N, -1), r.tip_wrench_torque(Q, F, 0)]\n";
    driver += "with open(sys.argv[3], 'w') as out:\n    for s in range(N):\n"
              "        out.write(' '.join(repr(float(x)) for x in np.concatenate([a[s] for a in rows])) + '\\n')\n";
    driver += "def worst(f, inputs, extra):\n"
              "    got = f(*[batch[k] for k in inputs], *extra)\n"
              "    got = got if isinstance(got, tuple) else (got,)\n"
              "    error = 0.0\n"
              "    for s in range(N):\n"
              "        one = f(*[batch[k][s] for k in inputs], *extra)\n"
              "        for g, o in zip(got, one if isinstance(one, tuple) else (one,)):\n"
              "            o = np.asarray(o)\n"
              "            if g.shape != (N,) + o.shape:\n"
              "                return float('inf')\n"
              "            error = max(error, float(np.abs(g[s] - o).max()) / max(1.0, float(np.abs(o).max())))\n"
              "    return error\n";
    // Blocks of 16 states here (8,192 by default), so that these 100 take the path of a larger N.
    driver += "r._block = 16\nwith open(sys.argv[4], 'w') as out:\n";
    for (const Callable& c : functions) {
      std::string inputs;
      for (const std::string& i : c.inputs) inputs += "'" + i + "', ";
      for (std::size_t frame = 0; frame < std::max<std::size_t>(c.frames, 1); ++frame)
        driver += "    out.write('" + c.name + " " + std::to_string(frame) + " ' + repr(worst(r." + c.name + ", (" + inputs + "), " +
                  (c.frames ? "(" + std::to_string(frame) + ",)" : std::string("()")) + ")) + '\\n')\n";
    }
    driver += "for call in (lambda: r.mass_matrix(np.zeros(" + std::to_string(m.nq() + 1) + ")), lambda: r.mass_matrix(np.zeros((3, " +
              std::to_string(m.nq() + 1) + "))),\n             lambda: r.mass_matrix(np.zeros((2, 3, " + nq +
              "))), lambda: r.inverse_dynamics(Q, QD[:50], QDD)):\n"
              "    try:\n        call()\n        sys.exit(3)\n    except ValueError as e:\n        sys.stderr.write(str(e) + '\\n')\n";
    const std::string script = scratch.write(name + "_driver.py", driver);
    const std::string out = (scratch.dir / (name + ".out")).string(), err = (scratch.dir / (name + ".err")).string();
    const std::string rows = (scratch.dir / (name + ".rows")).string(), each = (scratch.dir / (name + ".each")).string();
    REQUIRE(eomgen::testing::run("/usr/bin/python3 '" + script + "' '" + scratch.dir.string() + "' '" + in + "' '" + rows + "' '" + each +
                                 "' >'" + out + "' 2>'" + err + "'") == 0);
    compare(m, states, eomgen::testing::read_text(out));
    compare(m, states, eomgen::testing::read_text(rows));
    compare_lines(eomgen::testing::read_text(rows), eomgen::testing::read_text(out), 1e-12);
    check_batched(functions, eomgen::testing::read_text(each));
    const std::string q1 = std::to_string(m.nq() + 1);
    CHECK(eomgen::testing::read_text(err) ==
          "mass_matrix: q has " + q1 + " entries, expected " + nq + "\n" +
          "mass_matrix: q has " + q1 + " columns, expected " + nq + " (an (N, " + nq + ") array: N states, one a row)\n" +
          "mass_matrix: q has shape (2, 3, " + nq + "), expected (" + nq + ",) for one state or (N, " + nq + ") for N\n" +
          "inverse_dynamics: qd has 50 rows (states), q has 100\n");
  }
}

TEST_CASE("--lang matlab: the class's static methods, run by GNU Octave, equal the runtime on 100 states, one at a time and all at once, and check their inputs" * eomgen::testing::external_programs_only) {
  const eomgen::testing::Scratch scratch;
  for (const std::string& name : robots) {
    CAPTURE(name);
    const eomgen::model::Model m = load(name);
    const auto [text, functions] = generated_callables(m, name, "matlab");
    scratch.write(name + ".m", text);
    const std::vector<State> states = random_states(m, 100);
    const std::string in = scratch.write(name + ".states", states_text(states));
    const std::string nq = std::to_string(m.nq()), nv = std::to_string(m.nv()), r = name + ".";
    // Row vectors in, as a student would write them; the results are columns.
    std::string driver = "args = argv();\naddpath(args{1});\nX = load(args{2});\nF = [1 2 3 4 5 6];\n";
    driver += "for s = 1:size(X, 1)\n  x = X(s, :);\n";
    driver += "  q = x(1:" + nq + "); qd = x(" + nq + " + (1:" + nv + ")); qdd = x(" + nq + " + " + nv + " + (1:" + nv + ")); tau = x(" + nq +
              " + 2 * " + nv + " + (1:" + nv + "));\n";
    driver += "  M = " + r + "mass_matrix(q);\n  T = " + r + "tip_pose(q, 1);\n";
    driver += "  out = [reshape(M.', 1, []), " + r + "inverse_dynamics(q, qd, qdd).', " + r + "forward_dynamics(q, qd, tau).', " + r +
              "gravity_vector(q).', " + r + "coriolis_vector(q, qd).', " + r + "kinetic_energy(q, qd), reshape(T.', 1, []), " + r +
              "tip_wrench_torque(q, F, 1).'];\n";
    driver += "  printf('%.17g ', out);\n  printf('\\n');\nend\n";
    driver += "try\n  " + r + "mass_matrix(zeros(1, " + std::to_string(m.nq() + 1) + "));\n  exit(3);\ncatch e\n  fprintf(2, '%s\\n', e.message);\nend\n";
    driver += "try\n  " + r + "tip_pose(zeros(1, " + nq + "), " + std::to_string(m.tips.size() + 1) + ");\n  exit(4);\ncatch e\n  fprintf(2, '%s\\n', e.message);\nend\n";
    // What a floating base does not define is an error with the reason, quotes and all.
    if (m.floating_base)
      driver += "try\n  " + r + "coriolis_matrix(zeros(1, " + nq + "), zeros(1, " + nv + "));\n  exit(5);\ncatch e\n  fprintf(2, '%s\\n', e.message);\nend\n";
    // All the states at once: N x nq and N x nv matrices, F one vector for every state; the
    // results' rows printed as above (a matrix's page s, a vector's row s). Then every function on
    // all of them (F_tip an N x 6 matrix) against its calls one state at a time.
    driver += "N = size(X, 1);\nQ = X(:, 1:" + nq + "); QD = X(:, " + nq + " + (1:" + nv + ")); QDD = X(:, " + nq + " + " + nv + " + (1:" + nv +
              ")); TAU = X(:, " + nq + " + 2 * " + nv + " + (1:" + nv + "));\nFT = (1 + (0:N - 1)' / N) * F;\n";
    driver += "M = " + r + "mass_matrix(Q); T = " + r + "tip_pose(Q, 1); tau = " + r + "inverse_dynamics(Q, QD, QDD); qdd = " + r +
              "forward_dynamics(Q, QD, TAU);\ng = " + r + "gravity_vector(Q); c = " + r + "coriolis_vector(Q, QD); K = " + r +
              "kinetic_energy(Q, QD); w = " + r + "tip_wrench_torque(Q, F, 1);\n";
    driver += "fid = fopen(args{3}, 'w');\nfor s = 1:N\n"
              "  fprintf(fid, '%.17g ', [reshape(M(:, :, s).', 1, []), tau(s, :), qdd(s, :), g(s, :), c(s, :), K(s), reshape(T(:, :, s).', 1, []), w(s, :)]);\n"
              "  fprintf(fid, '\\n');\nend\nfclose(fid);\nfid = fopen(args{4}, 'w');\n";
    const std::map<std::string, std::string> batch = {{"q", "Q"}, {"qd", "QD"}, {"qdd", "QDD"}, {"tau", "TAU"}, {"F_tip", "FT"}};
    for (const Callable& c : functions)
      for (std::size_t frame = 0; frame < std::max<std::size_t>(c.frames, 1); ++frame) {
        std::string all, one;
        for (const std::string& i : c.inputs) {
          all += (all.empty() ? "" : ", ") + batch.at(i);
          one += (one.empty() ? "" : ", ") + batch.at(i) + "(s, :)";
        }
        if (c.frames) all += ", " + std::to_string(frame + 1), one += ", " + std::to_string(frame + 1);
        const std::string k = std::to_string(c.results);
        driver += "R = cell(1, " + k + "); [R{:}] = " + r + c.name + "(" + all + ");\nworst = 0;\nfor s = 1:N\n  O = cell(1, " + k +
                  "); [O{:}] = " + r + c.name + "(" + one + ");\n";
        driver += "  for j = 1:" + k + "\n    o = O{j}; b = R{j};\n"
                  "    if isscalar(o), x = b(s); want = [N, 1]; elseif iscolumn(o), x = b(s, :).'; want = [N, numel(o)]; else x = b(:, :, s); want = [size(o), N]; end\n"
                  "    if ~isequal(size(b), want), worst = Inf; else worst = max(worst, max(abs(x(:) - o(:))) / max(1, max(abs(o(:))))); end\n"
                  "  end\nend\n";
        driver += "fprintf(fid, '" + c.name + " " + std::to_string(frame) + " %.17g\\n', worst);\n";
      }
    driver += "fclose(fid);\n";
    for (const std::string& call : {r + "mass_matrix(zeros(3, " + std::to_string(m.nq() + 1) + "))", r + "mass_matrix(zeros(2, 3, " + nq + "))",
                                    r + "inverse_dynamics(Q, QD(1:50, :), QDD)"})
      driver += "try\n  " + call + ";\n  exit(6);\ncatch e\n  fprintf(2, '%s\\n', e.message);\nend\n";
    const std::string script = scratch.write(name + "_driver.m", driver);
    const std::string out = (scratch.dir / (name + ".out")).string(), err = (scratch.dir / (name + ".err")).string();
    const std::string rows = (scratch.dir / (name + ".rows")).string(), each = (scratch.dir / (name + ".each")).string();
    REQUIRE(eomgen::testing::run("octave-cli --no-history --quiet '" + script + "' '" + scratch.dir.string() + "' '" + in + "' '" + rows +
                                 "' '" + each + "' >'" + out + "' 2>'" + err + "'") == 0);
    compare(m, states, eomgen::testing::read_text(out));
    compare(m, states, eomgen::testing::read_text(rows));
    compare_lines(eomgen::testing::read_text(rows), eomgen::testing::read_text(out), 1e-12);
    check_batched(functions, eomgen::testing::read_text(each));
    const std::string q1 = std::to_string(m.nq() + 1);
    std::string want = "mass_matrix: q has " + q1 + " entries, expected " + nq + "\ntip_pose: frame " +
                       std::to_string(m.tips.size() + 1) + " is not one of 1.." + std::to_string(m.tips.size()) + "\n";
    if (m.floating_base) want += "coriolis_matrix: " + eomgen::ir::undefined_reason("coriolis_matrix", std::nullopt).raw() + "\n";
    want += "mass_matrix: q is 3 x " + q1 + ", expected " + nq + " columns (an N x " + nq + " matrix: N states, one a row)\n" +
            "mass_matrix: q has 3 dimensions, expected a vector of " + nq + " entries or an N x " + nq + " matrix\n" +
            "inverse_dynamics: qd has 50 rows (states), the inputs before it 100\n";
    CHECK(eomgen::testing::read_text(err) == want);
  }
}

TEST_CASE("--name: a name one of the languages cannot take is refused by every language, before any output") {
  const eomgen::model::Model m = load("planar_2r");
  eomgen::emit::HeaderOptions options;
  for (const char* name : {"end", "lambda", "restrict", "Eigen", "sin"}) {
    CAPTURE(name);
    options.name = name;
    const std::string expected = "--name: expected a name that no output takes already, found '" + std::string(name) + "', ";
    for (const std::string language : {"python", "c", "matlab"})
      CHECK_THROWS_WITH(eomgen::emit::generate(m, options, eomgen::emit::backend(language)), doctest::Contains(expected.c_str()));
    CHECK_THROWS_WITH(eomgen::emit::generate(m, options, eomgen::emit::backend("cpp")), doctest::Contains("--name: expected a name that no output"));
  }
  options.name = std::string(64, 'a');
  CHECK_THROWS_WITH(eomgen::emit::generate(m, options, eomgen::emit::backend("matlab")),
                    doctest::Contains("at most 63 characters), found 'aaaa"));
}

#ifdef EOMGEN_CLI
TEST_CASE("cli: generate --lang writes NAME.py, NAME.h or NAME.m (--regressor and --stats too), and refuses another language in one line") {
  const eomgen::testing::Scratch scratch;
  const std::string cli = std::string("'") + EOMGEN_CLI + "'", dir = (scratch.dir / "out").string();
  REQUIRE(eomgen::testing::run(cli + " generate robots/planar_2r.yaml --lang python -o '" + dir + "'") == 0);
  REQUIRE(eomgen::testing::run(cli + " generate robots/planar_2r.yaml --lang c --name arm -o '" + dir + "'") == 0);
  CHECK(eomgen::testing::contains(eomgen::testing::read_text(dir + "/planar_2r.py"), "def inverse_dynamics(q, qd, qdd, p=None):"));
  CHECK(eomgen::testing::contains(eomgen::testing::read_text(dir + "/arm.h"),
                                  "regenerate with: eomgen generate robots/planar_2r.yaml --lang c --name arm -o DIR"));
  const std::string err = (scratch.dir / "err").string();
  REQUIRE(eomgen::testing::run(cli + " generate robots/planar_2r.yaml --lang matlab -o '" + dir + "'") == 0);
  CHECK(eomgen::testing::contains(eomgen::testing::read_text(dir + "/planar_2r.m"), "    function tau = inverse_dynamics(q, qd, qdd, p)"));
  CHECK(eomgen::testing::run(cli + " generate robots/planar_2r.yaml --lang fortran -o '" + dir + "' 2>'" + err + "'") == 2);
  CHECK(eomgen::testing::read_text(err) == "eomgen: --lang: expected one of c, cpp, matlab, python, found 'fortran'\n");
  CHECK(!std::filesystem::exists(dir + "/planar_2r.f90"));
  // --stats counts the routines of the language's file (no tangent rows outside C++).
  const std::string stats = (scratch.dir / "stats").string();
  REQUIRE(eomgen::testing::run(cli + " generate robots/planar_2r.yaml --lang c --stats -o '" + dir + "' >'" + stats + "'") == 0);
  const std::string counts = eomgen::testing::read_text(stats);
  CHECK(eomgen::testing::contains(counts, "planar_2r: operations per call\n"));
  CHECK(eomgen::testing::contains(counts, "  inverse_dynamics "));
  // --regressor in any language, and in the command that regenerates the file.
  REQUIRE(eomgen::testing::run(cli + " generate robots/planar_2r.yaml --lang matlab --regressor --name arm_regressor -o '" + dir + "'") == 0);
  const std::string with_regressor = eomgen::testing::read_text(dir + "/arm_regressor.m");
  CHECK(eomgen::testing::contains(with_regressor, "    function Y = base_regressor(q, qd, qdd)"));
  CHECK(eomgen::testing::contains(with_regressor, "    function beta = base_parameters(pi)"));
  CHECK(eomgen::testing::contains(with_regressor, "regenerate with: eomgen generate robots/planar_2r.yaml --regressor --lang matlab --name arm_regressor -o DIR"));
  // A singular M is said, as for the C++ header, and the functions it leaves undefined say why.
  const std::string singular = std::string(EOMGEN_SOURCE_DIR) + "/tests/data/singular/planar_2r_massless_link2.yaml";
  REQUIRE(eomgen::testing::run(cli + " generate '" + singular + "' --lang python -o '" + dir + "' 2>'" + err + "'") == 0);
  CHECK(eomgen::testing::contains(eomgen::testing::read_text(err), "warning: " + singular + ": M is singular in joint joint2"));
  CHECK(eomgen::testing::contains(eomgen::testing::read_text(dir + "/planar_2r_massless_link2.py"),
                                  "    raise NotImplementedError(\"forward_dynamics: M is singular in joint joint2"));
}
#endif

TEST_CASE("--lang c --regressor: NAME_regressor, NAME_base_regressor and the parameters equal the runtime's, row-major" * eomgen::testing::external_programs_only) {
  const eomgen::testing::Scratch scratch;
  for (const eomgen::model::Model& m : regressor_robots()) {
    const std::string& name = m.name;
    CAPTURE(name);
    const RegressorReference r = regressor_reference(m);
    scratch.write(name + ".h", generated_regressor(m, "c"));
    const std::vector<State> states = random_states(m, 10);
    const std::string in = scratch.write(name + ".states", states_text(states));
    const std::string nq = std::to_string(m.nq()), nv = std::to_string(m.nv()), P = std::to_string(r.P), B = std::to_string(r.B);
    std::string driver = "#include <stdio.h>\n#include \"" + name + ".h\"\n";
    driver += "static void put(const double* x, int n) { for (int k = 0; k < n; ++k) printf(\"%.17g \", x[k]); }\n";
    driver += "static const double pi_random[" + P + "] = " + literal_list(r.pi_random, "{", "}") + ";\n";
    driver += "int main(void) {\n  double q[" + nq + "], qd[" + nv + "], qdd[" + nv + "], tau[" + nv + "], t[" + nv + "];\n";
    driver += "  double Y[" + nv + " * " + P + "], Yb[" + nv + " * " + B + "], pi[" + P + "], beta[" + B + "];\n  int k;\n";
    std::string upper;
    for (const char ch : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    driver += "  if (" + upper + "_NUM_PARAMETERS != " + P + " || " + upper + "_NUM_BASE_PARAMETERS != " + B + ") return 4;\n";
    driver += "  for (;;) {\n    if (scanf(\"%lf\", &q[0]) != 1) break;\n";
    driver += "    for (k = 1; k < " + nq + "; ++k) if (scanf(\"%lf\", &q[k]) != 1) return 1;\n";
    for (const char* v : {"qd", "qdd", "tau"})
      driver += "    for (k = 0; k < " + nv + "; ++k) if (scanf(\"%lf\", &" + std::string(v) + "[k]) != 1) return 1;\n";
    driver += "    " + name + "_regressor(q, qd, qdd, Y); put(Y, " + nv + " * " + P + ");\n";
    driver += "    " + name + "_base_regressor(q, qd, qdd, Yb); put(Yb, " + nv + " * " + B + ");\n";
    driver += "    " + name + "_inverse_dynamics(q, qd, qdd, NULL, t); put(t, " + nv + ");\n    printf(\"\\n\");\n  }\n";
    driver += "  " + name + "_standard_parameters(NULL, pi); put(pi, " + P + ");\n";
    driver += "  " + name + "_base_parameters(NULL, beta); put(beta, " + B + ");\n";
    driver += "  " + name + "_base_parameters(pi_random, beta); put(beta, " + B + ");\n  printf(\"\\n\");\n";
    driver += "  for (k = 0; k < " + P + "; ++k) printf(\"%s\\n\", " + name + "_parameter_names[k]);\n";
    driver += "  for (k = 0; k < " + B + "; ++k) printf(\"%s\\n\", " + name + "_base_parameter_names[k]);\n  return 0;\n}\n";
    const std::string source = scratch.write(name + "_driver.c", driver);
    const std::string exe = (scratch.dir / (name + "_driver")).string(), out = (scratch.dir / (name + ".out")).string();
    REQUIRE(eomgen::testing::run("gcc -std=c99 -Wall -Wextra -Wpedantic -Werror -O1 -I'" + scratch.dir.string() + "' '" + source +
                                 "' -lm -o '" + exe + "'") == 0);
    REQUIRE(eomgen::testing::run("'" + exe + "' <'" + in + "' >'" + out + "'") == 0);
    compare_regressor(m, r, states, eomgen::testing::read_text(out));
  }
}

TEST_CASE("--lang python --regressor: regressor, base_regressor and the parameters equal the runtime's, as NumPy arrays" * eomgen::testing::external_programs_only) {
  const eomgen::testing::Scratch scratch;
  for (const eomgen::model::Model& m : regressor_robots()) {
    const std::string& name = m.name;
    CAPTURE(name);
    const RegressorReference r = regressor_reference(m);
    scratch.write(name + ".py", generated_regressor(m, "python"));
    const std::vector<State> states = random_states(m, 10);
    const std::string in = scratch.write(name + ".states", states_text(states));
    const std::string nq = std::to_string(m.nq()), nv = std::to_string(m.nv());
    std::string driver = "import sys\nimport numpy as np\nsys.path.insert(0, sys.argv[1])\nimport " + name + " as r\n";
    driver += "pi_random = np.array(" + literal_list(r.pi_random, "[", "]") + ")\n";
    driver += "assert (r.num_parameters, r.num_base_parameters) == (" + std::to_string(r.P) + ", " + std::to_string(r.B) + ")\n";
    driver += "def put(*arrays):\n    print(' '.join(repr(float(x)) for x in np.concatenate([np.ravel(a) for a in arrays])))\n";
    driver += "for row in np.atleast_2d(np.loadtxt(sys.argv[2])):\n";
    driver += "    q, qd, qdd = row[:" + nq + "], row[" + nq + ":" + nq + "+" + nv + "], row[" + nq + "+" + nv + ":" + nq + "+2*" + nv + "]\n";
    driver += "    Y, Yb = r.regressor(q, qd, qdd), r.base_regressor(q, qd, qdd)\n";
    driver += "    assert Y.shape == (r.nv, r.num_parameters) and Yb.shape == (r.nv, r.num_base_parameters)\n";
    driver += "    put(Y, Yb, r.inverse_dynamics(q, qd, qdd))\n";
    driver += "put(r.standard_parameters(), r.base_parameters(), r.base_parameters(pi_random))\n";
    driver += "for n in r.parameter_names + r.base_parameter_names:\n    print(n)\n";
    // Both regressors on the 10 states at once: (N, nv, P) and (N, nv, B), each page the state's.
    driver += "X = np.atleast_2d(np.loadtxt(sys.argv[2]))\nQ, QD, QDD = X[:, :" + nq + "], X[:, " + nq + ":" + nq + "+" + nv + "], X[:, " + nq +
              "+" + nv + ":" + nq + "+2*" + nv + "]\n";
    driver += "for f, P in ((r.regressor, r.num_parameters), (r.base_regressor, r.num_base_parameters)):\n"
              "    Y = f(Q, QD, QDD)\n"
              "    if Y.shape != (len(X), r.nv, P):\n        sys.exit(f'{f.__name__}: shape {Y.shape}')\n"
              "    for s in range(len(X)):\n"
              "        one = f(Q[s], QD[s], QDD[s])\n"
              "        if np.abs(Y[s] - one).max() > 1e-12 * max(1.0, np.abs(one).max()):\n"
              "            sys.exit(f'{f.__name__}: state {s} differs by {np.abs(Y[s] - one).max()}')\n";
    driver += "try:\n    r.base_parameters(np.zeros(" + std::to_string(r.P + 1) + "))\n    sys.exit(3)\nexcept ValueError as e:\n"
              "    sys.stderr.write(str(e) + '\\n')\n";
    const std::string script = scratch.write(name + "_driver.py", driver);
    const std::string out = (scratch.dir / (name + ".out")).string(), err = (scratch.dir / (name + ".err")).string();
    REQUIRE(eomgen::testing::run("/usr/bin/python3 '" + script + "' '" + scratch.dir.string() + "' '" + in + "' >'" + out + "' 2>'" + err +
                                 "'") == 0);
    compare_regressor(m, r, states, eomgen::testing::read_text(out));
    CHECK(eomgen::testing::read_text(err) ==
          "base_parameters: pi has " + std::to_string(r.P + 1) + " entries, expected " + std::to_string(r.P) + "\n");
  }
}

TEST_CASE("--lang matlab --regressor: the class's regressor, base_regressor and parameters, run by GNU Octave, equal the runtime's" * eomgen::testing::external_programs_only) {
  const eomgen::testing::Scratch scratch;
  for (const eomgen::model::Model& m : regressor_robots()) {
    const std::string& name = m.name;
    CAPTURE(name);
    const RegressorReference r = regressor_reference(m);
    scratch.write(name + ".m", generated_regressor(m, "matlab"));
    const std::vector<State> states = random_states(m, 10);
    const std::string in = scratch.write(name + ".states", states_text(states));
    const std::string nq = std::to_string(m.nq()), nv = std::to_string(m.nv()), c = name + ".";
    std::string driver = "args = argv();\naddpath(args{1});\nX = load(args{2});\n";
    driver += "pi_random = " + literal_list(r.pi_random, "[", "]") + ";\n";
    driver += "if " + c + "num_parameters ~= " + std::to_string(r.P) + " || " + c + "num_base_parameters ~= " + std::to_string(r.B) +
              ", exit(4); end\n";
    driver += "for s = 1:size(X, 1)\n  x = X(s, :);\n";
    driver += "  q = x(1:" + nq + "); qd = x(" + nq + " + (1:" + nv + ")); qdd = x(" + nq + " + " + nv + " + (1:" + nv + "));\n";
    driver += "  Y = " + c + "regressor(q, qd, qdd);\n  Yb = " + c + "base_regressor(q, qd, qdd);\n";
    driver += "  if ~isequal(size(Y), [" + nv + ", " + c + "num_parameters]) || ~isequal(size(Yb), [" + nv + ", " + c +
              "num_base_parameters]), exit(5); end\n";
    driver += "  printf('%.17g ', [reshape(Y.', 1, []), reshape(Yb.', 1, []), " + c + "inverse_dynamics(q, qd, qdd).']);\n  printf('\\n');\nend\n";
    // pi_random as a row: a vector either way, as the other inputs.
    driver += "printf('%.17g ', [" + c + "standard_parameters().', " + c + "base_parameters().', " + c + "base_parameters(pi_random).']);\n";
    driver += "printf('\\n');\nnames = [" + c + "parameter_names, " + c + "base_parameter_names];\n";
    driver += "for k = 1:numel(names)\n  printf('%s\\n', names{k});\nend\n";
    // Both regressors on the 10 states at once: nv x P x N and nv x B x N, each page the state's.
    driver += "Q = X(:, 1:" + nq + "); QD = X(:, " + nq + " + (1:" + nv + ")); QDD = X(:, " + nq + " + " + nv + " + (1:" + nv + "));\n";
    driver += "Ys = {" + c + "regressor(Q, QD, QDD), " + c + "base_regressor(Q, QD, QDD)};\n"
              "P = [" + c + "num_parameters, " + c + "num_base_parameters];\n"
              "for j = 1:2\n  if ~isequal(size(Ys{j}), [" + nv + ", P(j), size(X, 1)]), exit(6); end\n"
              "  for s = 1:size(X, 1)\n"
              "    if j == 1, one = " + c + "regressor(Q(s, :), QD(s, :), QDD(s, :)); else one = " + c + "base_regressor(Q(s, :), QD(s, :), QDD(s, :)); end\n"
              "    if max(max(abs(Ys{j}(:, :, s) - one))) > 1e-12 * max(1, max(abs(one(:)))), exit(7); end\n"
              "  end\nend\n";
    driver += "try\n  " + c + "base_parameters(zeros(1, " + std::to_string(r.P + 1) + "));\n  exit(3);\ncatch e\n  fprintf(2, '%s\\n', e.message);\nend\n";
    const std::string script = scratch.write(name + "_driver.m", driver);
    const std::string out = (scratch.dir / (name + ".out")).string(), err = (scratch.dir / (name + ".err")).string();
    REQUIRE(eomgen::testing::run("octave-cli --no-history --quiet '" + script + "' '" + scratch.dir.string() + "' '" + in + "' >'" + out +
                                 "' 2>'" + err + "'") == 0);
    compare_regressor(m, r, states, eomgen::testing::read_text(out));
    CHECK(eomgen::testing::read_text(err) ==
          "base_parameters: pi has " + std::to_string(r.P + 1) + " entries, expected " + std::to_string(r.P) + "\n");
  }
}
