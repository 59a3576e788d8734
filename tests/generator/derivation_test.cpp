// `eomgen print --derivation`: the step-by-step derivation of the 2R (the notes' Example 2). Every
// printed step's expression is checked against the others symbolically (sum K_i = K, L = K - P,
// v_i = dp_i/dt, the derivatives of L, d/dt dL/dqd_i - dL/dq_i = tau_i = M qdd + c + g), the
// output is deterministic, matches the golden files tests/data/planar_2r_derivation.{txt,tex}
// (EOMGEN_UPDATE_GOLDEN=1 rewrites them), and the standalone LaTeX compiles with pdflatex.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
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
        for (const char* step : {"1. Kinematics", "kinetic and potential energy", "3. The Lagrangian",
                                 "4. Lagrange's equations", "5. Gathered into the textbook form"})
          CHECK_MESSAGE(text.find(step) != std::string::npos, step);
        const std::string time_derivative =
            format == "latex" ? "\\frac{d}{dt}\\frac{\\partial \\mathcal{L}}" : ascii ? "d/dt dL/d" : "d/dt \u2202L/\u2202";
        std::size_t count = 0;
        for (auto at = text.find(time_derivative); at != std::string::npos; at = text.find(time_derivative, at + 1)) ++count;
        CHECK(count == static_cast<std::size_t>(m.dof()) + 1);
      }
    // Each body apart: as many as the links' bodies, never merged (Example 1's link is two).
    std::size_t bodies = 0;
    for (const auto& j : m.joints) bodies += std::max<std::size_t>(1, j.parts.size()) + j.attached.size();
    REQUIRE(d.bodies.size() == bodies);
    REQUIRE(d.joints.size() == size_t(n));
    ex K = 0, P = 0;
    for (const auto& l : d.bodies) {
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

TEST_CASE("derivation: Example 1's two bodies each at their own centre of mass, never merged into one") {
  const model::Model m = load_robot("example1_1dof");
  REQUIRE(m.joints.size() == 1);
  REQUIRE(m.joints[0].parts.size() == 2);
  const auto eq = symbolic::derive_closed_form(m);
  const auto d = emit::derivation_steps(m, eq);
  REQUIRE(d.bodies.size() == 2);
  CHECK(d.bodies[0].name.raw() == "part1_mass");
  CHECK(d.bodies[1].name.raw() == "part2_mass");
  const std::string text = emit::print_derivation(m, eq, options("text", true));
  CAPTURE(text);
  // m1 at (l1, 0, 0) and m2 at (l1 + l2 cos phi, 0, l2 sin phi) in the joint frame, turned by theta.
  for (const char* line : {"  x1 = l1*cos(theta)\n", "  y1 = l1*sin(theta)\n", "  z2 = l2*sin(phi)\n",
                           "  xd1 = -l1*thetad*sin(theta)\n", "  K1 = 1/2*m1*l1^2*thetad^2\n", "  P1 = 0\n",
                           "  P2 = m2*l2*g*sin(phi)\n", "1. Kinematics: each body's own centre of mass",
                           "2. Each body's kinetic and potential energy", "  K = K1 + K2,  P = P1 + P2,  L = K - P\n",
                           "(the bodies: 1: part1_mass of bent_link, mass m1; 2: part2_mass of bent_link, mass m2)"})
    CHECK_MESSAGE(text.find(line) != std::string::npos, line);
  CHECK(text.find("(m1 + m2)") == std::string::npos);  // no composite centre of mass divided by the total mass
  CHECK(text.find("/(") == std::string::npos);
  // The bodies' energies sum to the link's.
  CHECK(symbolic::linearize_trig((d.bodies[0].K + d.bodies[1].K - eq.links[0].K).normal(), eq.angles).expand().normal().is_zero());
  CHECK(symbolic::linearize_trig((d.bodies[0].P + d.bodies[1].P - eq.links[0].P).normal(), eq.angles).expand().normal().is_zero());
}

TEST_CASE("derivation: L printed as K - P, each grouped apart") {
  const model::Model m = load_robot("planar_2r");
  const std::string text = emit::print_derivation(m, symbolic::derive_closed_form(m), options("text", true));
  CAPTURE(text);
  CHECK(text.find("  L = 1/2*m1*L1^2*thetad1^2 + 1/2*m2*L1^2*thetad1^2 + m2*L1*L2*cos(theta2)*(thetad1^2 + thetad1*thetad2) + "
                  "1/2*m2*L2^2*thetad1^2 + m2*L2^2*thetad1*thetad2 + 1/2*m2*L2^2*thetad2^2 - ((m1 + m2)*L1*g*sin(theta1) + "
                  "m2*L2*g*sin(theta1 + theta2))\n") != std::string::npos);
  // A single potential term is subtracted as it is (the PPP: P = (m1 + m2 + m3) d1 g).
  const model::Model ppp = load_robot("cartesian_ppp");
  const std::string t3 = emit::print_derivation(ppp, symbolic::derive_closed_form(ppp), options("text", true));
  CAPTURE(t3);
  CHECK(t3.find(" - (m1 + m2 + m3)*d1*g\n") != std::string::npos);
}

TEST_CASE("derivation: Lagrange's equations assembled as a matrix equation, tau = M qdd + c + g") {
  const model::Model m = load_robot("planar_2r");
  const auto eq = symbolic::derive_closed_form(m);
  const std::string ascii = emit::print_derivation(m, eq, options("text", true));
  CAPTURE(ascii);
  CHECK(ascii.find("  [tau1] = [M11  M12][thetadd1] + [c1] + [g1]\n"
                   "  [tau2]   [M21  M22][thetadd2]   [c2]   [g2]\n") != std::string::npos);
  const std::string unicode = emit::print_derivation(m, eq, options("text"));
  CAPTURE(unicode);
  CHECK(unicode.find("  ⎡τ₁⎤ = ⎡M₁₁  M₁₂⎤⎡θ̈₁⎤ + ⎡c₁⎤ + ⎡g₁⎤\n"
                     "  ⎣τ₂⎦   ⎣M₂₁  M₂₂⎦⎣θ̈₂⎦   ⎣c₂⎦   ⎣g₂⎦\n") != std::string::npos);
  const std::string latex = emit::print_derivation(m, eq, options("latex"));
  CAPTURE(latex);
  CHECK(latex.find("\\begin{bmatrix} \\tau_{1} \\\\ \\tau_{2} \\end{bmatrix} = \\begin{bmatrix} M_{11} & M_{12} \\\\ "
                   "M_{21} & M_{22} \\end{bmatrix}\\begin{bmatrix} \\ddot{\\theta}_{1} \\\\ \\ddot{\\theta}_{2} \\end{bmatrix} + "
                   "\\begin{bmatrix} c_{1} \\\\ c_{2} \\end{bmatrix} + \\begin{bmatrix} g_{1} \\\\ g_{2} \\end{bmatrix}") !=
        std::string::npos);
  // The entries follow, each on its own line.
  CHECK(ascii.find("  M11 = m1*L1^2 + m2*(L1^2 + 2*L1*L2*cos(theta2) + L2^2)\n") != std::string::npos);
}

TEST_CASE("derivation: factors in textbook order on the notes' examples: numbers, masses, lengths, g, then sin and cos") {
  const model::Model rp = load_robot("planar_rp");
  const std::string text = emit::print_derivation(rp, symbolic::derive_closed_form(rp), options("text", true));
  CAPTURE(text);
  for (const char* line : {"  g1 = (m1*L1 + m2*d2)*g*cos(theta1)\n", "  g2 = m2*g*sin(theta1)\n",
                           "  P2 = m2*d2*g*sin(theta1)\n", "  P1 = m1*L1*g*sin(theta1)\n"})
    CHECK_MESSAGE(text.find(line) != std::string::npos, line);
  const model::Model two = load_robot("planar_2r");
  const std::string t2 = emit::print_derivation(two, symbolic::derive_closed_form(two), options("latex"));
  CHECK(t2.find("m_{2} L_{2} g \\cos(\\theta_{1} + \\theta_{2})") != std::string::npos);
  // The order is by role, not by the order the description lists its parameters in.
  const eomgen::testing::Scratch scratch;
  std::string yaml = read_text(fs::path(EOMGEN_SOURCE_DIR) / "robots" / "planar_2r.yaml");
  const std::string params = yaml.substr(yaml.find("parameters:\n"), yaml.find("gravity:") - yaml.find("parameters:\n"));
  std::string reversed = "parameters:\n";
  std::istringstream lines(params.substr(std::string("parameters:\n").size()));
  std::vector<std::string> entries;
  for (std::string l; std::getline(lines, l);) entries.insert(entries.begin(), l);
  for (const auto& e : entries) reversed += e + "\n";
  yaml.replace(yaml.find(params), params.size(), reversed);
  std::ofstream(scratch.dir / "reversed.yaml") << yaml;
  const model::Model r = description::load((scratch.dir / "reversed.yaml").string());
  REQUIRE(r.parameters.front().name == "g");
  const std::string tr = emit::print_derivation(r, symbolic::derive_closed_form(r), options("text", true));
  CAPTURE(tr);
  CHECK(tr.find("  g2 = m2*L2*g*cos(theta1 + theta2)\n") != std::string::npos);
  // Within a role the description's order stays: m2 before m1 here.
  CHECK(tr.find("  g1 = m2*L2*g*cos(theta1 + theta2) + (m2 + m1)*L1*g*cos(theta1)\n") != std::string::npos);
}

TEST_CASE("derivation: the description's own words at the head, text and LaTeX") {
  const model::Model m = load_robot("example1_1dof");
  const auto eq = symbolic::derive_closed_form(m);
  const std::string text = emit::print_derivation(m, eq, options("text", true));
  CAPTURE(text);
  CHECK(text.rfind("example1_1dof: The notes' Example 1, a 1-DOF link of two parts", 0) == 0);
  CHECK(text.find("part 1 leaves the axis horizontally") != std::string::npos);
  CHECK(text.find("\n  m1 = 1 kg: point mass at the end of part 1\n") != std::string::npos);
  CHECK(text.find("\n  phi = 0.5235987755982988 rad: constant angle of part 2 above the horizontal") != std::string::npos);
  const std::string standalone = emit::print_derivation(m, eq, emit::parse_print_options("latex", "", false, true));
  CAPTURE(standalone);
  CHECK(standalone.find("part 1 leaves the axis horizontally") != std::string::npos);
  CHECK(standalone.find("\\item $m_{1} = 1$~$\\mathrm{kg}$: point mass at the end of part 1\n") != std::string::npos);
  CHECK(standalone.find("\\item $g = 9.81$~$\\mathrm{m}/\\mathrm{s}^{2}$: gravitational acceleration\n") != std::string::npos);
  const std::string fragment = emit::print_derivation(m, eq, options("latex"));
  CHECK(fragment.find("% m1: point mass at the end of part 1\n") != std::string::npos);
}
