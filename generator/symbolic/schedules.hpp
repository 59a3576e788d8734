// What each function of the generated code computes, as candidate schedules: for every function of
// the signatures' table (ir/signature.hpp), one or more ways to compute its outputs on the
// structured form's DAG (Lagrange's equations, Newton-Euler, composite rigid bodies, tangent rows,
// the LDL^T and tree solves), each a list of named expressions. The IR (ir/schedule.hpp) turns
// each candidate into a routine and keeps the cheapest; the emitters only print. A new function is
// one entry in the table and one derivation here.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "symbolic/dag.hpp"
#include "symbolic/structured.hpp"

namespace eomgen::symbolic {

/// One output of a function: a named matrix of expressions over the DAG's nodes and leaves (a
/// scalar is 1 x 1), named as the function's result names it in every language ("M", "dtau_dq").
struct Quantity {
  std::string name;
  GiNaC::matrix value;
  bool symmetric = false;  // only the entries r <= k are computed; the others mirror them
  Quantity(std::string n, GiNaC::matrix v, bool sym = false) : name(std::move(n)), value(std::move(v)), symmetric(sym) {}
};
/// A 1 x 1 quantity.
Quantity scalar(std::string name, const GiNaC::ex& e);

/// Tangent rows (Dag::TangentProgram) computed whole, four lanes at a time, and which output
/// entries are their lanes.
struct TangentRows {
  std::vector<Dag::TangentProgram::Row> rows;
  struct Entry {
    std::size_t output;  // index into the schedule's outputs
    unsigned r, k;       // the entry
    int row;
    unsigned lane;
  };
  /// Each such output entry is its lane plus the entry's expression in the outputs (mostly zero;
  /// h's friction in dynamics_terms). Of a symmetric output, either triangle's; the emitter
  /// writes the entry and its mirror.
  std::vector<Entry> entries;
};

/// One way to compute a function.
struct Schedule {
  std::vector<Quantity> outputs;
  TangentRows rows;
  std::string name;  // "Newton-Euler", "M: composite rigid bodies, c + g: Newton-Euler"
  Schedule(Quantity o, std::string s) : outputs{std::move(o)}, name(std::move(s)) {}
  Schedule(std::vector<Quantity> o, std::string s) : outputs(std::move(o)), name(std::move(s)) {}
  Schedule(std::vector<Quantity> o, TangentRows r, std::string s) : outputs(std::move(o)), rows(std::move(r)), name(std::move(s)) {}
};

/// A function's candidates; a function templated on the tip frame has one entry per frame, in
/// the frames' order.
struct FunctionSchedules {
  std::string function;  // its name in ir::header_signatures()
  std::vector<Schedule> candidates;
};

struct ScheduleOptions {
  /// Derive forward dynamics and its derivatives (false where M is singular for every Params).
  bool forward_dynamics = true;
  /// A fixed base's M, C and derivatives also as tangent rows, for the C++ header; otherwise
  /// every entry is an expression.
  bool tangent_rows = false;
  /// Only these functions are derived; none: all.
  std::optional<std::set<std::string>> selection;
  /// The operations of a routine that computes `s` (ir::cost): the derivation picks by it among
  /// the forms of a part that several candidates share (the tangents' slack), where making each
  /// form a candidate would repeat the work after it.
  std::function<int(const Schedule& s)> cost;
};

/// The functions of the header, in the header's order: mass_matrix, coriolis_vector,
/// coriolis_matrix, gravity_vector, inverse_dynamics, forward_dynamics, kinetic_energy,
/// potential_energy, friction_torque (zero when the model has no friction), tip_wrench_torque, ...
/// forward_dynamics's input torques are the symbols `tau_in` it makes. forward_dynamics is left
/// out when options.forward_dynamics is false or a pivot of M's LDL^T is zero for every
/// parameter value; coriolis_matrix on a floating base.
std::vector<FunctionSchedules> function_schedules(const model::Model& model, StructuredEquations& eq,
                                                  std::vector<GiNaC::symbol>& tau_in, const ScheduleOptions& options);

/// Where M(q) is singular at the parameters' defaults: a massless distal link, a massless subtree,
/// a joint that moves no inertia about its axis. forward_dynamics is undefined there.
struct Singularity {
  std::vector<int> joints;       // 0-based: the joints whose pivot in M's LDL^T vanishes
  bool every_parameter = false;  // singular for any Params too (structural), not only at the defaults
  model::Text text;              // "joint joint2 (link2 has no mass)": names the description's
};

/// Checked numerically: M(q) at a few seeded random q, a pivot below 1e-12 of M's largest
/// diagonal entry at every one of them.
std::optional<Singularity> find_singularity(const model::Model& model, const StructuredEquations& eq);

}  // namespace eomgen::symbolic
