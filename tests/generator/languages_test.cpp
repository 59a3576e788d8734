// eomgen generate --lang c|python|matlab: the C99 header compiled with gcc -std=c99 -Wall -Wextra
// -Wpedantic -Werror, the Python module run by Debian's python3 with NumPy and the MATLAB class by
// GNU Octave (octave-cli), each on 100 seeded
// random states of a chain with symbolic parameters, one with friction, a tree and a floating base,
// and of three robots with coupled joints (a gripper, a tree, a floating base), against the
// runtime: M, tau, qdd, g, c, K, the tip pose and J_b^T F.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "emit/languages.hpp"
#include "eomgen/runtime.hpp"
#include "generator/coupled_models.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/header_check_detail.hpp"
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

const std::vector<std::string> robots = {"planar_2r", "puma560", "torso_two_arms", "ur5_floating",
                                          // with coupled joints (generator/coupled_models.hpp)
                                          "panda_gripper", "torso_coupled", "ur5_floating_coupled"};

eomgen::model::Model load(const std::string& name) {
  for (const eomgen::testing::CoupledCase& c : eomgen::testing::coupled_cases())
    if (c.name == name) return c.coupled;
  return eomgen::description::load(std::string(EOMGEN_SOURCE_DIR) + "/robots/" + name + ".yaml");
}

std::string generated(const eomgen::model::Model& m, const std::string& name, eomgen::emit::Language language) {
  eomgen::emit::HeaderOptions options;
  options.name = name;
  options.source = "robots/" + name + ".yaml";
  return eomgen::emit::generate_language(m, options, language).text;
}

}  // namespace

TEST_CASE("--lang c: the C99 header compiles with -Wall -Wextra -Wpedantic -Werror and equals the runtime on 100 states") {
  const eomgen::testing::Scratch scratch;
  for (const std::string& name : robots) {
    CAPTURE(name);
    const eomgen::model::Model m = load(name);
    scratch.write(name + ".h", generated(m, name, eomgen::emit::Language::c));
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

TEST_CASE("--lang python: the NumPy module equals the runtime on 100 states, and says what is wrong with an input") {
  const eomgen::testing::Scratch scratch;
  for (const std::string& name : robots) {
    CAPTURE(name);
    const eomgen::model::Model m = load(name);
    scratch.write(name + ".py", generated(m, name, eomgen::emit::Language::python));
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
    driver += "try:\n    r.mass_matrix(np.zeros(" + std::to_string(m.nq() + 1) + "))\n    sys.exit(3)\nexcept ValueError as e:\n"
              "    sys.stderr.write(str(e) + '\\n')\n";
    const std::string script = scratch.write(name + "_driver.py", driver);
    const std::string out = (scratch.dir / (name + ".out")).string(), err = (scratch.dir / (name + ".err")).string();
    REQUIRE(eomgen::testing::run("/usr/bin/python3 '" + script + "' '" + scratch.dir.string() + "' '" + in + "' >'" + out + "' 2>'" + err +
                                 "'") == 0);
    compare(m, states, eomgen::testing::read_text(out));
    CHECK(eomgen::testing::read_text(err) == "mass_matrix: q has " + std::to_string(m.nq() + 1) + " entries, expected " + nq + "\n");
  }
}

TEST_CASE("--lang matlab: the class's static methods, run by GNU Octave, equal the runtime on 100 states and check their inputs") {
  const eomgen::testing::Scratch scratch;
  for (const std::string& name : robots) {
    CAPTURE(name);
    const eomgen::model::Model m = load(name);
    scratch.write(name + ".m", generated(m, name, eomgen::emit::Language::matlab));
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
    const std::string script = scratch.write(name + "_driver.m", driver);
    const std::string out = (scratch.dir / (name + ".out")).string(), err = (scratch.dir / (name + ".err")).string();
    REQUIRE(eomgen::testing::run("octave-cli --no-history --quiet '" + script + "' '" + scratch.dir.string() + "' '" + in + "' >'" + out +
                                 "' 2>'" + err + "'") == 0);
    compare(m, states, eomgen::testing::read_text(out));
    std::string want = "mass_matrix: q has " + std::to_string(m.nq() + 1) + " entries, expected " + nq + "\ntip_pose: frame " +
                       std::to_string(m.tips.size() + 1) + " is not one of 1.." + std::to_string(m.tips.size()) + "\n";
    if (m.floating_base) want += "coriolis_matrix: " + eomgen::emit::undefined_reason("coriolis_matrix", std::nullopt).raw() + "\n";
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
    for (const auto language : {eomgen::emit::Language::python, eomgen::emit::Language::c, eomgen::emit::Language::matlab})
      CHECK_THROWS_WITH(eomgen::emit::generate_language(m, options, language), doctest::Contains(expected.c_str()));
    CHECK_THROWS_WITH(eomgen::emit::generate_header(m, options), doctest::Contains("--name: expected a name that no output"));
  }
  options.name = std::string(64, 'a');
  CHECK_THROWS_WITH(eomgen::emit::generate_language(m, options, eomgen::emit::Language::matlab),
                    doctest::Contains("at most 63 characters), found 'aaaa"));
}

#ifdef EOMGEN_CLI
TEST_CASE("cli: generate --lang writes NAME.py, NAME.h or NAME.m (--regressor too), and refuses another language or --stats in one line") {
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
  CHECK(eomgen::testing::read_text(err) == "eomgen: --lang: expected cpp, c, python or matlab, found 'fortran'\n");
  CHECK(eomgen::testing::run(cli + " generate robots/planar_2r.yaml --lang c --stats -o '" + dir + "' 2>'" + err + "'") == 2);
  CHECK(eomgen::testing::read_text(err) == "eomgen: --stats: applies to the C++ header only (--lang cpp)\n");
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
