// `eomgen print --newton-euler` and `--closed-form-matrices`: every printed quantity (T_{i,i-1},
// V_i, Vdot_i, F_i, tau_i; W, L, A, G, M) against the runtime's RNEA, ClosedForm and CRBA at
// random states, the golden files of the 2R and the notes' RP (tests/data/*_newton_euler.* and
// *_closed_form_matrices.*; EOMGEN_UPDATE_GOLDEN=1 rewrites them), the standalone LaTeX compiled,
// --at on a six-joint robot, and the command line's errors.
#include <doctest/doctest.h>

#include <filesystem>
#include <random>
#include <sstream>

#include "emit/newton_euler_print.hpp"
#include "eomgen/closed_form.hpp"
#include "eomgen/crba.hpp"
#include "eomgen/rnea.hpp"
#include "error.hpp"
#include "model/to_runtime.hpp"
#include "support/checks.hpp"
#include "support/properties.hpp"
#include "support/robots.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"

using namespace eomgen;
using eomgen::testing::check_data_golden;
using eomgen::testing::contains;
using eomgen::testing::load_robot;
using eomgen::testing::read_text;
using eomgen::testing::run;
namespace fs = std::filesystem;

namespace {

emit::PrintOptions options(const std::string& format, bool standalone = false) {
  return emit::parse_print_options(format, "", false, standalone);
}

Eigen::MatrixXd evaluate(const GiNaC::matrix& m, const GiNaC::exmap& at) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned k = 0; k < m.cols(); ++k) out(r, k) = model::evaluate(m(r, k), at);
  return out;
}

Eigen::MatrixXd homogeneous(const model::Pose& T, const GiNaC::exmap& at) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Identity(4, 4);
  out.topLeftCorner(3, 3) = evaluate(T.R, at);
  out.topRightCorner(3, 1) = evaluate(T.p, at);
  return out;
}

// The robots of up to four joints whose links carry no payload (the runtime's {i} is then at the
// link's own centre of mass, as the notes' frames here).
const char* const small_robots[] = {"planar_2r", "planar_rp", "cartesian_ppp", "example1_1dof", "compound_body", "elbow_3r", "scara"};

}  // namespace

TEST_CASE("newton-euler: T_{i,i-1}, V_i, Vdot_i, F_i and tau_i equal the runtime's RNEA at random states") {
  for (const std::string name : small_robots) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    if (m.dof() > symbolic::closed_form_max_dof) continue;
    const std::vector<emit::NotesLink> links = emit::notes_links(m);
    const emit::NewtonEulerSteps s = emit::newton_euler_steps(m, links);
    const Model<double> rt = model::to_runtime(m);
    Data<double> data(rt);
    const int n = m.dof();
    std::mt19937 rng(5);
    for (int sample = 0; sample < 4; ++sample) {
      const testing::VecX q = testing::random_state(rng, n, M_PI), qd = testing::random_state(rng, n, 2),
                          qdd = testing::random_state(rng, n, 3);
      GiNaC::exmap at = m.defaults();
      for (int k = 0; k < n; ++k) {
        const model::Joint& j = m.joints[static_cast<std::size_t>(k)];
        at[j.q] = q[k], at[j.qd] = qd[k], at[j.qdd] = qdd[k];
      }
      const testing::VecX tau_rt = rnea(rt, data, q, qd, qdd);
      for (int i = 0; i < n; ++i) {
        CAPTURE(i);
        const auto k = static_cast<std::size_t>(i);
        CHECK((evaluate(links[k].A, at) - rt.A[k]).norm() < 1e-12);
        CHECK((evaluate(links[k].G, at) - rt.G[k].matrix()).norm() < 1e-12 * (1 + rt.G[k].matrix().norm()));
        CHECK((homogeneous(links[k].M, at) - rt.M[k].matrix()).norm() < 1e-12);
        Transform<double> T;
        rt.motion[k].transform(q[i], T);
        CHECK((homogeneous(s.T[k], at) - T.matrix()).norm() < 1e-12);
        const Eigen::VectorXd V = evaluate(s.V[k], at), Vd = evaluate(s.Vd[k], at), F = evaluate(s.F[k], at);
        CHECK((V - data.V[k]).norm() <= 1e-12 * (1 + data.V[k].norm()));
        CHECK((Vd - data.Vd[k]).norm() <= 1e-12 * (1 + data.Vd[k].norm()));
        CHECK((F - data.F[k]).norm() <= 1e-12 * (1 + data.F[k].norm()));
      }
      const testing::VecX tau = evaluate(s.tau, at);
      CHECK_CLOSE(tau, tau_rt, 1e-12);
    }
  }
}

TEST_CASE("closed-form matrices: W, L, A, G and M = A^T L^T G L A equal the runtime's ClosedForm and CRBA") {
  for (const std::string name : small_robots) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    if (m.dof() > emit::closed_form_matrices_max_dof) continue;
    const std::vector<emit::NotesLink> links = emit::notes_links(m);
    const emit::ClosedFormMatrices cf = emit::closed_form_matrices(m, links);
    const Model<double> rt = model::to_runtime(m);
    Data<double> data(rt);
    ClosedForm<double> reference(rt);
    std::vector<Transform<double>> T(static_cast<std::size_t>(m.dof()));
    const int n = m.dof();
    std::mt19937 rng(7);
    for (int sample = 0; sample < 4; ++sample) {
      const testing::VecX q = testing::random_state(rng, n, M_PI);
      GiNaC::exmap at = m.defaults();
      for (int k = 0; k < n; ++k) at[m.joints[static_cast<std::size_t>(k)].q] = q[k];
      const Eigen::MatrixXd M_ref = reference.mass_matrix(rt, q, T);
      CHECK((evaluate(cf.W, at) - reference.W).norm() < 1e-12 * (1 + reference.W.norm()));
      CHECK((evaluate(cf.L, at) - reference.L).norm() < 1e-12 * (1 + reference.L.norm()));
      CHECK((evaluate(cf.A, at) - reference.A).norm() < 1e-12);
      CHECK((evaluate(cf.G, at) - reference.G).norm() < 1e-12 * (1 + reference.G.norm()));
      const testing::MatX M = evaluate(cf.M, at), M_crba = crba(rt, data, q);
      CHECK_CLOSE(M, M_ref, 1e-12);
      CHECK_CLOSE(M, M_crba, 1e-12);
    }
  }
}

TEST_CASE("newton-euler and closed-form matrices: deterministic, and the golden files of the 2R and the notes' RP") {
  for (const std::string name : {"planar_2r", "planar_rp"}) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    const model::Model second = load_robot(name);  // distinct GiNaC symbols
    const std::string text = emit::print_newton_euler(m, options("text"));
    CHECK(text == emit::print_newton_euler(second, options("text")));
    CHECK(contains(text, "τ (Newton-Euler) = τ (Lagrange): holds"));
    check_data_golden(name + "_newton_euler.txt", text);
    check_data_golden(name + "_newton_euler.tex", emit::print_newton_euler(m, options("latex")));
    const std::string matrices = emit::print_closed_form_matrices(m, options("text"));
    CHECK(matrices == emit::print_closed_form_matrices(second, options("text")));
    CHECK(contains(matrices, "M (A^T L^T G L A) = M (Lagrange): holds"));
    check_data_golden(name + "_closed_form_matrices.txt", matrices);
    check_data_golden(name + "_closed_form_matrices.tex", emit::print_closed_form_matrices(m, options("latex")));
    CHECK(contains(emit::print_newton_euler(m, options("markdown")), "## Forward iterations"));
    CHECK(contains(emit::print_closed_form_matrices(m, options("markdown")), "\\mathcal{W}"));
  }
}

TEST_CASE("newton-euler and closed-form matrices: what they refuse") {
  const model::Model ur5 = load_robot("ur5");
  CHECK_THROWS_AS(emit::print_newton_euler(ur5, options("text")), EmitError);
  CHECK_THROWS_AS(emit::print_closed_form_matrices(ur5, options("text")), EmitError);
  CHECK_THROWS_AS(emit::print_newton_euler(load_robot("planar_2r"), options("json")), EmitError);
  CHECK_THROWS_AS(emit::print_closed_form_matrices(load_robot("planar_2r"), options("json")), EmitError);
  CHECK_THROWS_AS(emit::notes_links(load_robot("ur5_floating")), EmitError);
}

TEST_CASE("closed-form matrices --at: a six-joint robot at numbers, M checked against the runtime's") {
  const model::Model ur5 = load_robot("ur5");
  REQUIRE(ur5.dof() == 6);
  const std::vector<double> q = emit::parse_joint_values("q=0.1,-0.4,1.2,0.3,-0.7,2", ur5);
  CHECK(q == std::vector<double>{0.1, -0.4, 1.2, 0.3, -0.7, 2});
  const std::string text = emit::print_closed_form_matrices(ur5, options("text"), q);
  CHECK(contains(text, "at q = (0.1,-0.4,1.2,0.3,-0.7,2)"));
  CHECK(contains(text, "M (A^T L^T G L A) = M (the runtime's composite rigid bodies): holds"));
  CHECK(contains(text, "T₆,₅ ="));
  // The printed M at 6 digits is the runtime's.
  const Model<double> rt = model::to_runtime(ur5);
  Data<double> data(rt);
  const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), 6);
  const Eigen::MatrixXd M = crba(rt, data, qv);
  // M's rows as printed (six significant digits): "  M =" then "    [a, b, ...]".
  const std::size_t at = text.find("\n  M =\n");
  REQUIRE(at != std::string::npos);
  std::istringstream rows(text.substr(at + 7));
  for (int r = 0; r < 6; ++r) {
    std::string row;
    std::getline(rows, row);
    CAPTURE(row);
    REQUIRE(row.rfind("    [", 0) == 0);
    std::istringstream entries(row.substr(5));
    for (int k = 0; k < 6; ++k) {
      double value = 0;
      char separator = 0;
      entries >> value >> separator;
      CHECK(value == doctest::Approx(M(r, k)).epsilon(1e-5).scale(1e-5));
    }
  }
  CHECK(contains(emit::print_closed_form_matrices(ur5, options("latex", true), q), "\\end{document}"));
}

TEST_CASE("closed-form matrices --at: bad values are refused, saying what was expected and what was found") {
  const model::Model m = load_robot("planar_2r");
  const auto message = [&](const std::string& text) {
    try {
      emit::parse_joint_values(text, m);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(message("q=1,2") == "accepted");
  CHECK(message("0.1,0.2") == "--at: expected q=VALUES (one number per joint, comma-separated: q=0.1,0.2), found '0.1,0.2'");
  CHECK(message("q=1") == "--at: q: expected 2 values (one per joint of planar_2r), found 1");
  CHECK(message("q=1,2,3") == "--at: q: expected 2 values (one per joint of planar_2r), found 3");
  CHECK(message("q=1,x") == "--at: q: expected a finite number for joint 2, found 'x'");
  CHECK(message("q=") == "--at: q: expected a finite number for joint 1, found ''");
  CHECK(message("q=1,") == "--at: q: expected a finite number for joint 2, found ''");
  CHECK(message("q=nan,1") == "--at: q: expected a finite number for joint 1, found 'nan'");
  CHECK(message("q=1e999,1") == "--at: q: expected a finite number for joint 1, found '1e999'");
}

#ifdef EOMGEN_CLI
TEST_CASE("newton-euler and closed-form matrices: the command line, its errors, and the standalone LaTeX compiled") {
  REQUIRE(run("command -v pdflatex > /dev/null 2>&1") == 0);
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::string cli = EOMGEN_CLI;
  const auto robot = [](const std::string& name) { return "'" + (fs::path(EOMGEN_SOURCE_DIR) / "robots" / (name + ".yaml")).string() + "'"; };
  const fs::path data = fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data";
  REQUIRE(run(cli + " print " + robot("planar_2r") + " --newton-euler > '" + (dir / "ne.txt").string() + "'") == 0);
  CHECK(read_text(dir / "ne.txt") == read_text(data / "planar_2r_newton_euler.txt"));
  REQUIRE(run(cli + " print " + robot("planar_rp") + " --closed-form-matrices --format latex > '" + (dir / "cf.tex").string() + "'") == 0);
  CHECK(read_text(dir / "cf.tex") == read_text(data / "planar_rp_closed_form_matrices.tex"));
  for (const auto& entry : std::vector<std::pair<std::string, std::string>>{
           {"planar_2r", "--newton-euler"}, {"planar_rp", "--newton-euler"}, {"planar_2r", "--closed-form-matrices"},
           {"elbow_3r", "--closed-form-matrices"}, {"ur5", "--closed-form-matrices --at q=0.1,-0.4,1.2,0.3,-0.7,2"}}) {
    // Not a structured binding: CAPTURE's lambda may not name one in C++17 (clang refuses).
    const std::string& name = entry.first;
    const std::string& flag = entry.second;
    CAPTURE(name);
    CAPTURE(flag);
    const std::string stem = name + "_" + std::to_string(flag.size());
    REQUIRE(run(cli + " print " + robot(name) + " " + flag + " --format latex --standalone > '" + (dir / (stem + ".tex")).string() + "'") == 0);
    CHECK(run("cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error " + stem + ".tex > /dev/null 2>&1") == 0);
    CHECK(fs::exists(dir / (stem + ".pdf")));
  }
  const auto status = [&](const std::string& args) {
    return run(cli + " print " + args + " > /dev/null 2> '" + (dir / "err.txt").string() + "'");
  };
  CHECK(status(robot("ur5") + " --closed-form-matrices --at q=1,2") == 2);
  CHECK(read_text(dir / "err.txt") == "eomgen: --at: q: expected 6 values (one per joint of ur5), found 2\n");
  CHECK(status(robot("ur5") + " --closed-form-matrices --at 'q=1,2,3,4,5,six'") == 2);
  CHECK(read_text(dir / "err.txt") == "eomgen: --at: q: expected a finite number for joint 6, found 'six'\n");
  CHECK(status(robot("planar_2r") + " --at q=1,2") == 2);
  CHECK(read_text(dir / "err.txt") == "eomgen: --at: applies to --closed-form-matrices\n");
  CHECK(status(robot("planar_2r") + " --newton-euler --closed-form-matrices") == 2);
  CHECK(status(robot("planar_2r") + " --newton-euler --derivation") == 2);
  CHECK(status(robot("planar_2r") + " --newton-euler --format json") == 2);
  CHECK(status(robot("ur5") + " --newton-euler") == 2);
  CHECK(status(robot("ur5") + " --closed-form-matrices") == 2);
  CHECK(contains(read_text(dir / "err.txt"), "--at q=... prints them at numbers"));
}
#endif
