#include "ir/schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "error.hpp"

namespace eomgen::ir {

Output output(const symbolic::Quantity& q) { return matrix_output(q.name, q.value, q.symmetric); }

namespace {

std::vector<Output> outputs(const std::vector<symbolic::Quantity>& qs) {
  std::vector<Output> out;
  for (const symbolic::Quantity& q : qs) out.push_back(output(q));
  return out;
}

/// Throws std::logic_error unless `outputs` are s's results: the same names in order, and shapes
/// that agree with the results' (the fixed sizes exact, nv and nq the same throughout).
void check_outputs(const Signature& s, const std::vector<Output>& outputs, const std::string& schedule) {
  std::string problem;
  if (outputs.size() != s.results.size()) problem = fmt::format("{} outputs for {} results", outputs.size(), s.results.size());
  std::map<Size, unsigned> robot_sizes;
  for (std::size_t k = 0; problem.empty() && k < outputs.size(); ++k) {
    const Result& r = s.results[k];
    const Output& o = outputs[k];
    if (o.name != r.name) problem = fmt::format("output {} is {}, the result {}", k, o.name, r.name);
    for (const auto& [size, n] : {std::pair{r.rows, o.rows}, std::pair{r.cols, o.cols}}) {
      const unsigned fixed = fixed_size(size);
      const unsigned expected = fixed ? fixed : robot_sizes.emplace(size, n).first->second;
      if (problem.empty() && n != expected) problem = fmt::format("{} is {} x {}, not of its result's shape", o.name, o.rows, o.cols);
    }
  }
  if (!problem.empty()) throw std::logic_error(fmt::format("ir::choose: {} ({}): {}", s.name, schedule, problem));
}

}  // namespace

int cost(const symbolic::Dag& dag, const symbolic::Schedule& s) {
  return make_routine(dag, s.name, outputs(s.outputs), s.rows).ops().total();
}

Routine choose(const symbolic::Dag& dag, symbolic::FunctionSchedules f) {
  std::optional<Routine> best;
  int best_ops = 0;
  const bool several = f.candidates.size() > 1;
  const Signature& s = signature(f.function);
  for (symbolic::Schedule& c : f.candidates) {
    std::vector<Output> made = outputs(c.outputs);
    check_outputs(s, made, c.name);
    Routine r = make_routine(dag, f.function, std::move(made), std::move(c.rows));
    r.schedule = several ? c.name : "";
    const int ops = several ? r.ops().total() : 0;
    if (!best || ops < best_ops) best = std::move(r), best_ops = ops;
  }
  if (!best) throw std::logic_error("ir::choose: no candidate for " + f.function);
  best->signature = &s;
  return std::move(*best);
}

std::vector<Routine> header_routines(const model::Model& model, symbolic::StructuredEquations& eq, std::vector<GiNaC::symbol>& tau_in,
                                     const std::function<void(const std::string&)>& progress, bool forward_dynamics,
                                     bool tangent_rows, const std::optional<std::set<std::string>>& selection) {
  symbolic::ScheduleOptions options{forward_dynamics, tangent_rows, selection,
                                    [&](const symbolic::Schedule& s) { return cost(eq.dag, s); }};
  std::vector<symbolic::FunctionSchedules> functions = symbolic::function_schedules(model, eq, tau_in, options);
  std::vector<Routine> out;
  for (symbolic::FunctionSchedules& f : functions) {
    if (progress) progress(fmt::format("routine {} ({} candidates, {} DAG nodes)", f.function, f.candidates.size(), eq.dag.size()));
    out.push_back(choose(eq.dag, std::move(f)));
  }
  return out;
}

model::Text undefined_reason(const std::string& function, const std::optional<symbolic::Singularity>& singular) {
  if (signature(function).defined_if == Defined::fixed_base)
    return "a floating base's velocities are quasi-velocities, for which M has no Christoffel symbols; coriolis_vector gives c";
  return "M is singular in " + (singular ? singular->text : model::Text("a joint whose pivot in its LDL^T is zero")) +
         " for any Params; give those links mass and inertia, or the joints an armature";
}

std::set<std::string> parse_functions(const std::string& text) {
  const auto& table = header_signatures();
  std::set<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto& composites = composite_functions();
    const auto composite = std::find_if(composites.begin(), composites.end(), [&](const Composite& c) { return c.name == item; });
    if (composite == composites.end() && std::none_of(table.begin(), table.end(), [&](const Signature& s) { return s.name == item; })) {
      std::string known;
      for (const Signature& s : table) known += (known.empty() ? "" : ", ") + s.name;
      for (const Composite& c : composites) known += ", " + c.name;
      throw UsageError("--functions", fmt::format("expected names of the header's functions separated by commas ({}), found '{}'",
                                                  known, item));
    }
    out.insert(item);
    // A composite comes with what it calls.
    if (composite != composites.end()) out.insert(composite->uses.begin(), composite->uses.end());
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::vector<HeaderFunction> header_functions(const std::vector<Routine>& routines, const std::optional<symbolic::Singularity>& singular,
                                             const std::optional<std::set<std::string>>& selection) {
  std::vector<HeaderFunction> out;
  for (const Signature& s : header_signatures()) {
    if (selection && !selection->count(s.name)) continue;
    HeaderFunction f{&s, {}, ""};
    for (const Routine& r : routines)
      if (r.name == s.name) f.routines.push_back(&r);
    if (f.routines.empty()) {
      // Only a function defined under a condition can be missing: any other is a bug.
      if (s.defined_if == Defined::always) throw std::logic_error("header_functions: no routine for " + s.name);
      f.reason = undefined_reason(s.name, singular);
    }
    out.push_back(std::move(f));
  }
  return out;
}


}  // namespace eomgen::ir
