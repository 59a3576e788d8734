// The Params' own arithmetic set apart (ir/prepared.hpp) and the dynamics over the base parameters
// (symbolic::dynamics_of_parameters): the routines compute what they computed before, and a call
// costs what Khalil and Kleinfinger's customized Newton-Euler costs (OpenSYMORO's counts for the
// same arms, as the operation counts of the header's banner count them).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "emit/backend.hpp"
#include "emit/cpp/backend.hpp"
#include "ir/prepared.hpp"
#include "ir/schedule.hpp"
#include "support/robot_files.hpp"
#include "support/symbolic_checks.hpp"

using namespace eomgen;
using eomgen::testing::load_robot;
using GiNaC::ex;

namespace {

const ir::Routine& routine(const emit::Unit& unit, const std::string& name) {
  for (const ir::Routine& r : unit.routines)
    if (r.name == name) return r;
  throw std::logic_error("no routine " + name);
}

}  // namespace

TEST_CASE("set apart, the Params' values make each routine compute what it computed before") {
  for (const std::string name : {"planar_2r", "elbow_3r", "scara"}) {
    CAPTURE(name);
    const model::Model m = load_robot(name);
    REQUIRE(!m.parameters.empty());
    symbolic::StructuredEquations eq = symbolic::derive_structured(m);
    std::vector<GiNaC::symbol> tau_in;
    const std::vector<ir::Routine> before = ir::header_routines(m, eq, tau_in);
    std::vector<ir::Routine> after = before;
    ir::ParameterValues values;
    ir::set_apart_parameters(after, m, values);
    CHECK(!values.values.empty());
    // Each value reads the parameters and the values before it alone.
    for (std::size_t k = 0; k < values.values.size(); ++k)
      for (GiNaC::const_preorder_iterator it = values.values[k].value.preorder_begin(); it != values.values[k].value.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) {
          const bool parameter = std::any_of(m.parameters.begin(), m.parameters.end(), [&](const model::Parameter& p) { return ex(p.symbol).is_equal(*it); });
          CHECK((parameter || (values.is_value(*it) && values.index_of(*it) < k)));
        }
    for (std::size_t r = 0; r < before.size(); ++r) {
      CAPTURE(before[r].name);
      // No parameter is read but through a value, and the values are no more than the routine's.
      for (const ir::Assignment& a : after[r].assignments)
        for (const model::Parameter& p : m.parameters) CHECK(!a.value.has(p.symbol));
      CHECK(after[r].ops().total() <= before[r].ops().total());
      const std::vector<ex> was = ir::inline_routine(before[r]), is = ir::inline_routine(after[r]);
      REQUIRE(was.size() == is.size());
      // At random values of every symbol, the same for both.
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> u(0.5, 1.5);
      GiNaC::exmap at;
      for (std::size_t k = 0; k < was.size(); ++k)
        for (const ex& e : {was[k], is[k]})
          for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
            if (GiNaC::is_a<GiNaC::symbol>(*it) && !at.count(*it)) at[*it] = u(rng);
      for (std::size_t k = 0; k < was.size(); ++k) {
        const double a = GiNaC::ex_to<GiNaC::numeric>(was[k].subs(at).evalf()).to_double();
        const double b = GiNaC::ex_to<GiNaC::numeric>(is[k].subs(at).evalf()).to_double();
        CHECK(std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)));
      }
    }
  }
}

TEST_CASE("with all 60 inertial parameters in Params, a call given a Prepared costs no more than OpenSYMORO's customized "
          "Newton-Euler; inverse_dynamics_base as little as the same arm at numeric values, within OpenSYMORO's additions") {
  // OpenSYMORO's counts (mul / add, the banner's rule): 60 standard parameters symbolic, then the
  // base parameters (287 and 301 mul: one fewer each than eomgen's Newton-Euler over beta).
  struct Target {
    const char* robot;
    int mul, add, base_mul, base_add;
  };
  for (const Target t : {Target{"rx90", 331, 282, 287, 226}, Target{"puma560_mdh", 345, 296, 301, 240}}) {
    CAPTURE(t.robot);
    const model::Model m = load_robot(t.robot);
    CHECK(m.parameters.size() == 60);
    emit::HeaderOptions options;
    options.regressor = true;
    options.functions = std::set<std::string>{"inverse_dynamics"};
    const emit::Unit unit = emit::prepare(m, options, emit::backend("cpp"));
    const ir::Routine& id = routine(unit, "inverse_dynamics");
    const ir::OpCount call = id.ops(), params = id.prepared_ops();
    MESSAGE(std::string(t.robot), ": inverse_dynamics ", call.text(), "; the Params' part ", params.text(), "; inverse_dynamics_base ",
            unit.regressor->base_dynamics.ops().text());
    CHECK(call.mul <= t.mul);
    CHECK(call.add <= t.add);
    CHECK(call.div == 0);
    // The centres of mass of first moments are the Params' part: divisions there, none per call.
    CHECK(params.div > 0);
    // Newton-Euler over beta: a few products of a number and a beta more than the Prepared call,
    // which has the numbers folded into its values; far below Y_b beta.
    const ir::OpCount base = unit.regressor->base_dynamics.ops();
    CHECK(base.mul <= call.mul + 3);
    CHECK(base.mul <= t.base_mul + 1);
    CHECK(base.add <= t.base_add);
    CHECK(base.div == 0);
    const ir::OpCount by_regressor = unit.regressor->routines.at(1).ops();
    CHECK(base.mul * 3 < by_regressor.mul * 2);
  }
}
