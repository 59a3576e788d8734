// The IR's choice among the candidate schedules of each function (symbolic/schedules.hpp): every
// candidate made a routine, the one with the fewest operations kept; and the functions of the
// signatures' table paired with their routines, or with the reason the model does not define them.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ir/routine.hpp"
#include "ir/signature.hpp"
#include "model/model.hpp"
#include "symbolic/schedules.hpp"

namespace eomgen::ir {

/// The routine's output of a quantity.
Output output(const symbolic::Quantity& q);
/// The operations of a routine that computes `s`: what candidates are compared by.
int cost(const symbolic::Dag& dag, const symbolic::Schedule& s);
/// The routine of f's cheapest candidate (the first of equals), with f's signature; its schedule
/// named where there were several.
Routine choose(const symbolic::Dag& dag, symbolic::FunctionSchedules f);

/// The routines of the header, in the header's order (symbolic::function_schedules, each chosen).
/// `tangent_rows`: a fixed base's derivatives as rows of lanes (ir::Rows), for the C++ header.
/// `progress` is told each function as it is scheduled.
std::vector<Routine> header_routines(const model::Model& model, symbolic::StructuredEquations& eq, std::vector<GiNaC::symbol>& tau_in,
                                     const std::function<void(const std::string&)>& progress = {}, bool forward_dynamics = true,
                                     bool tangent_rows = false, const std::optional<std::set<std::string>>& selection = std::nullopt);

/// The names of `eomgen generate --functions mass_matrix,inverse_dynamics`: each one of the
/// header's table (header_signatures) or a composite (composite_functions, which brings the
/// functions it calls); UsageError (--functions) for an empty list or an unknown name, with the
/// names there are.
std::set<std::string> parse_functions(const std::string& text);

/// Why the model does not define `function` (forward_dynamics and its derivatives where M is
/// singular for any Params, coriolis_matrix on a floating base), as every emitter says it.
model::Text undefined_reason(const std::string& function, const std::optional<symbolic::Singularity>& singular);

/// One function of the header, in the header's order: its routines (one per tip frame for a
/// function templated on the frame), or none and the reason the model does not define it.
struct HeaderFunction {
  const Signature* signature;
  std::vector<const Routine*> routines;
  model::Text reason;  // where `routines` is empty (it may name joints and links)
};

/// The functions of the table that `routines` define and, in their places, those the model does
/// not define (a signature's defined_if false: coriolis_matrix on a floating base, forward
/// dynamics where M is singular for any Params) with undefined_reason(); only those of
/// `selection` where it is given.
std::vector<HeaderFunction> header_functions(const std::vector<Routine>& routines, const std::optional<symbolic::Singularity>& singular,
                                             const std::optional<std::set<std::string>>& selection);

}  // namespace eomgen::ir
