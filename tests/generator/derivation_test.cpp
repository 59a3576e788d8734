// `eomgen print --derivation`: the step-by-step derivation of the 2R (the notes' Example 2). Every
// printed step's expression is checked against the others symbolically (sum K_i = K, L = K - P,
// v_i = dp_i/dt, the derivatives of L, d/dt dL/dqd_i - dL/dq_i = tau_i = M qdd + c + g), the
// output is deterministic, matches the golden files tests/data/planar_2r_derivation.{txt,tex}
// (EOMGEN_UPDATE_GOLDEN=1 rewrites them), and the standalone LaTeX compiles with pdflatex.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "description/load.hpp"
#include "support/robot_files.hpp"
#include "support/scratch.hpp"
#include "emit/derivation.hpp"
#include "emit/print.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/trig.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using GiNaC::ex;
namespace fs = std::filesystem;
using eomgen::testing::check_data_golden;

using eomgen::testing::read_text;
using eomgen::testing::run;

namespace {

emit::PrintOptions options(const std::string& format, bool ascii = false, bool standalone = false) {
  return emit::parse_print_options(format, "", ascii, standalone);
}

}  // namespace

TEST_CASE("derivation: every printed step of the 2R, 1-DOF, RP and PPP examples is consistent with the others") {
  for (const char* name : {"planar_2r", "example1_1dof", "planar_rp", "cartesian_ppp", "compound_body"}) {
    const std::string robot = name;
    CAPTURE(robot);
    REQUIRE_MESSAGE(fs::exists(fs::path(EOMGEN_SOURCE_DIR) / "robots" / (robot + ".yaml")), "robots/" << robot << ".yaml is missing");
    const model::Model m = load_robot(name);
    const auto eq = symbolic::derive_closed_form(m);
    const auto d = emit::derivation_steps(m, eq);
    // Zero in trigonometric normal form, or over a common denominator, or else (a parameter's
    // trigonometric function such as cos(-phi)) at a few random values of every symbol.
    std::vector<GiNaC::symbol> symbols = eq.q;
    symbols.insert(symbols.end(), eq.qd.begin(), eq.qd.end());
    symbols.insert(symbols.end(), eq.qdd.begin(), eq.qdd.end());
    for (const auto& p : m.parameters) symbols.push_back(p.symbol);
    const auto zero = [&](const ex& e) {
      ex x = symbolic::linearize_trig(e, eq.q);
      if (x.is_zero()) return true;
      if (x.normal().is_zero()) return true;
      for (int sample = 0; sample < 5; ++sample) {
        GiNaC::exmap values;
        for (size_t k = 0; k < symbols.size(); ++k) values[symbols[k]] = 0.3 + 0.17 * double((k * 7 + sample * 3) % 11);
        const ex v = GiNaC::evalf(x.subs(values));
        if (!GiNaC::is_a<GiNaC::numeric>(v) || std::abs(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) > 1e-9) return false;
      }
      return true;
    };
    const int n = m.dof();
    // Every printed form has the five steps, and d/dt dL/dqd once in general and once per joint.
    for (const std::string format : {"text", "latex"})
      for (bool ascii : {false, true}) {
        CAPTURE(format);
        CAPTURE(ascii);
        const std::string text = emit::print_derivation(m, eq, options(format, ascii));
        for (const char* step : {"1. Kinematics", "2. Each link's kinetic and potential energy", "3. The Lagrangian",
                                 "4. Lagrange's equations", "5. Gathered into the textbook form"})
          CHECK_MESSAGE(text.find(step) != std::string::npos, step);
        const std::string time_derivative =
            format == "latex" ? "\\frac{d}{dt}\\frac{\\partial \\mathcal{L}}" : ascii ? "d/dt dL/d" : "d/dt \u2202L/\u2202";
        std::size_t count = 0;
        for (auto at = text.find(time_derivative); at != std::string::npos; at = text.find(time_derivative, at + 1)) ++count;
        CHECK(count == static_cast<std::size_t>(m.dof()) + 1);
      }
    REQUIRE(d.links.size() == size_t(n));
    REQUIRE(d.joints.size() == size_t(n));
    ex K = 0, P = 0;
    for (int i = 0; i < n; ++i) {
      const auto& l = d.links[i];
      for (unsigned a = 0; a < 3; ++a) {
        ex dp = 0;
        for (int k = 0; k < n; ++k) dp += l.p(a, 0).diff(eq.q[k]) * eq.qd[k];
        CHECK(zero(dp - l.v(a, 0)));  // the printed velocity is the time derivative of the printed position
      }
      CHECK(zero(l.P + l.mass * (m.gravity(0, 0) * l.p(0, 0) + m.gravity(1, 0) * l.p(1, 0) + m.gravity(2, 0) * l.p(2, 0))));
      K += l.K;
      P += l.P;
    }
    CHECK(zero(K - eq.K));
    CHECK(zero(P - eq.P));
    CHECK(zero(d.K - eq.K));
    CHECK(zero(d.P - eq.P));
    CHECK(zero(d.L - (d.K - d.P)));
    for (int r = 0; r < n; ++r) {
      CAPTURE(r);
      const auto& j = d.joints[r];
      CHECK(zero(j.dL_dqd - d.L.diff(eq.qd[r])));
      CHECK(zero(j.dL_dq - d.L.diff(eq.q[r])));
      ex ddt = 0;
      for (int k = 0; k < n; ++k) ddt += j.dL_dqd.diff(eq.q[k]) * eq.qd[k] + j.dL_dqd.diff(eq.qd[k]) * eq.qdd[k];
      CHECK(zero(ddt - j.ddt_dL_dqd));
      CHECK(zero(j.ddt_dL_dqd - j.dL_dq - j.tau));
      CHECK(zero(j.tau - eq.tau(r, 0)));
      ex grouped = d.grouped.c(r, 0) + d.grouped.g(r, 0);
      for (int k = 0; k < n; ++k) grouped += d.grouped.M(r, k) * eq.qdd[k];
      CHECK(zero(grouped - j.tau));
    }
  }
}

TEST_CASE("derivation: the 2R's steps read as the notes write them (Example 2)") {
  const model::Model m = load_robot("planar_2r");
  const auto eq = symbolic::derive_closed_form(m);
  const std::string text = emit::print_derivation(m, eq, options("text", true));
  CAPTURE(text);
  for (const char* line : {
           "  x1 = L1*cos(theta1)\n", "  y1 = L1*sin(theta1)\n",
           "  x2 = L1*cos(theta1) + L2*cos(theta1 + theta2)\n", "  y2 = L1*sin(theta1) + L2*sin(theta1 + theta2)\n",
           "  xd1 = -L1*thetad1*sin(theta1)\n", "  yd1 = L1*thetad1*cos(theta1)\n",
           "  K1 = 1/2*m1*L1^2*thetad1^2\n", "  P1 = m1*L1*g*sin(theta1)\n",
           "  P2 = m2*(L1*g*sin(theta1) + L2*g*sin(theta1 + theta2))\n",
           "  M11 = m1*L1^2 + m2*(L1^2 + 2*L1*L2*cos(theta2) + L2^2)\n", "  M12 = m2*(L1*L2*cos(theta2) + L2^2)\n",
           "  M22 = m2*L2^2\n", "  c1 = -m2*L1*L2*sin(theta2)*(2*thetad1*thetad2 + thetad2^2)\n",
           "  c2 = m2*L1*L2*thetad1^2*sin(theta2)\n",
           "  g1 = (m1 + m2)*L1*g*cos(theta1) + m2*L2*g*cos(theta1 + theta2)\n",
           "  g2 = m2*L2*g*cos(theta1 + theta2)\n",
           // Lagrange's equations term by term, collected by the velocities and accelerations
           "  dL/dthetad1 = (m1*L1^2 + m2*(L1^2 + 2*L1*L2*cos(theta2) + L2^2))*thetad1 + m2*(L1*L2*cos(theta2) + L2^2)*thetad2\n",
           "  d/dt dL/dthetad2 = m2*(L1*L2*cos(theta2) + L2^2)*thetadd1 + m2*L2^2*thetadd2 - m2*L1*L2*thetad1*thetad2*sin(theta2)\n",
           "  dL/dtheta1 = -(m1 + m2)*L1*g*cos(theta1) - m2*L2*g*cos(theta1 + theta2)\n",
           "  dL/dtheta2 = -m2*L1*L2*sin(theta2)*(thetad1^2 + thetad1*thetad2) - m2*L2*g*cos(theta1 + theta2)\n",
           "  tau2 = m2*(L1*L2*cos(theta2) + L2^2)*thetadd1 + m2*L2^2*thetadd2 + m2*L1*L2*thetad1^2*sin(theta2) + m2*L2*g*cos(theta1 + theta2)\n"})
    CHECK_MESSAGE(text.find(line) != std::string::npos, line);
  CHECK(text.find("z1") == std::string::npos);  // the planar chain's z components are left out
}

TEST_CASE("derivation: deterministic, and the golden files of the 2R (text, LaTeX)") {
  const model::Model m = load_robot("planar_2r");
  const auto eq = symbolic::derive_closed_form(m);
  const std::string text = emit::print_derivation(m, eq, options("text"));
  const model::Model second = load_robot("planar_2r");  // distinct GiNaC symbols
  CHECK(text == emit::print_derivation(second, symbolic::derive_closed_form(second), options("text")));
  CHECK(text == emit::print_derivation(m, symbolic::derive_closed_form(m), options("text")));
  const std::string latex = emit::print_derivation(m, eq, options("latex"));
  CHECK(latex == emit::print_derivation(m, symbolic::derive_closed_form(m), options("latex")));
  check_data_golden("planar_2r_derivation.txt", text);
  check_data_golden("planar_2r_derivation.tex", latex);
  CHECK_THROWS_AS(emit::print_derivation(m, eq, options("json")), emit::EmitError);
}

#ifdef EOMGEN_CLI
TEST_CASE("derivation: the command line prints it, and its standalone LaTeX compiles with pdflatex") {
  REQUIRE(run("command -v pdflatex > /dev/null 2>&1") == 0);
  const eomgen::testing::Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::string cli = EOMGEN_CLI;
  const std::string robot = (fs::path(EOMGEN_SOURCE_DIR) / "robots" / "planar_2r.yaml").string();
  REQUIRE(run(cli + " print '" + robot + "' --derivation > '" + (dir / "out.txt").string() + "'") == 0);
  CHECK(read_text(dir / "out.txt") == read_text(fs::path(EOMGEN_SOURCE_DIR) / "tests" / "data" / "planar_2r_derivation.txt"));
  REQUIRE(run(cli + " print '" + robot + "' --derivation --format latex --standalone > '" +
              (dir / "planar_2r_derivation.tex").string() + "'") == 0);
  CHECK(run("cd '" + dir.string() +
            "' && pdflatex -interaction=nonstopmode -halt-on-error planar_2r_derivation.tex > /dev/null 2>&1") == 0);
  CHECK(fs::exists(dir / "planar_2r_derivation.pdf"));
  CHECK(run(cli + " print '" + robot + "' --derivation --format json > /dev/null 2>&1") == 2);
}
#endif
