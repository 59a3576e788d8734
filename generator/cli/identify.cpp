#include "cli/identify.hpp"

#include <fmt/format.h>

#include <iostream>

#include "cli/output.hpp"
#include "emit/yaml_writer.hpp"
#include "emit/escape.hpp"
#include "error.hpp"
#include "identify/identify.hpp"
#include "identify/log.hpp"
#include "identify/rates.hpp"

namespace eomgen::cli {

namespace {

std::string join(const std::vector<eomgen::model::Text>& items) {
  std::string out;
  for (const eomgen::model::Text& item : items) out += (out.empty() ? "" : ", ") + eomgen::emit::escape::terminal(item);
  return out;
}

}  // namespace

void run_identify(const model::Model& model, const IdentifyArguments& arguments) {
  // The log first: its errors need nothing of the regressor, which takes longer to derive.
  const identify::LogColumns columns = identify::log_columns(model);
  identify::Log log = identify::read_log(arguments.data, columns);
  // A log of t, q and tau (what a robot records): its rates estimated, and said so.
  std::string estimated;
  if (!log.has_qd || !log.has_qdd) {
    const identify::EstimatedRates rates = identify::estimate_rates(log, arguments.cutoff);
    estimated = rates.summary();
    log = rates.log;
  } else if (arguments.cutoff) {
    std::cerr << "eomgen: warning: " << arguments.data << ": --cutoff ignored: the log's qd and qdd columns are used as they are\n";
  }
  const identify::BaseRegressor base = identify::base_regressor_function(model);
  identify::PhysicalConstraint constraint;
  if (arguments.physical) constraint = {base.K, base.standard, identify::standard_parameter_values(model, base.standard)};
  const identify::IdentifyResult result =
      identify::identify(log, base.evaluate, base.names, base.expressions, arguments.physical ? &constraint : nullptr,
                         identify::FitOptions{arguments.weights != "none"});

  std::vector<std::string> labels;  // each joint's name; a floating base's entries as tau's columns
  for (std::size_t k = 0; k < columns.v_names.size(); ++k)
    labels.push_back(columns.v_names[k].empty() ? "tau" + std::to_string(k + 1) : emit::escape::terminal(columns.v_names[k]));
  const std::string text = arguments.format == "json" ? identify::identify_json(result) : identify::identify_text(result, labels);

  identify::AppliedParameters applied;
  std::string yaml;
  if (!arguments.output.empty()) {
    model::Model identified = model;
    if (arguments.physical) {
      // Every standard parameter of the consistent fit: the log's combinations, split as near the
      // description as physical consistency allows.
      std::vector<int> every(base.standard.size());
      for (std::size_t j = 0; j < every.size(); ++j) every[j] = static_cast<int>(j);
      applied = identify::apply_identified(identified, base.standard, every, result.standard_value);
    } else {
      applied = identify::apply_identified(identified, base.standard, base.single, result.value);
    }
    yaml = emit::write_yaml(identified);
  }

  if (!estimated.empty()) std::cerr << "eomgen identify: " << estimated << "\n";
  for (const std::string& warning : result.warnings) std::cerr << "eomgen: warning: " << warning << "\n";
  if (!arguments.output.empty()) {
    write_atomically(arguments.output, yaml);
    for (const std::string& warning : applied.warnings)
      std::cerr << "eomgen: warning: " << arguments.output << ": " << warning << "\n";
    if (!applied.undetermined.empty())
      std::cerr << "eomgen identify: " << arguments.output
                << ": the description's values kept where the log determines no standard parameter alone: "
                << join(applied.undetermined) << "\n";
  }
  write_stdout(text);
}

void run_excite(const model::Model& model, const ExciteArguments& arguments) {
  if (model.floating_base)
    throw UsageError("excite", "a floating base's motion cannot be commanded; excite the joints of the robot on a fixed base "
                               "(without --floating-base)");
  // The options' limits checked before the regressor, which takes longer to derive.
  const std::vector<identify::JointRange> ranges =
      identify::override_limits(identify::joint_ranges(model), arguments.max_velocity, arguments.max_acceleration);
  const identify::BaseRegressor base = identify::base_regressor_function(model);
  const identify::ExciteResult result =
      identify::excite(ranges, base.evaluate, static_cast<int>(base.names.size()), arguments.options);
  std::vector<std::string> names;  // each coordinate's joint: a description's names are printed escaped
  for (int k = 0; k < model.coordinates(); ++k)
    names.push_back(emit::escape::terminal(model.joints[static_cast<std::size_t>(model.independent_joint(k))].name));
  write_atomically(arguments.output, identify::excite_csv(result));
  write_stdout(fmt::format("{}: {} samples over {} s, at rest at both ends; condition number {:.4g} (the first random "
                           "trajectory's {:.4g})\n\nthe share of each limit it uses (of range: how far from the middle of the range towards "
                           "a limit; -: no limit)\n{}",
                           arguments.output, result.t.size(), model::shortest_decimal(arguments.options.period),
                           result.condition_number, result.initial_condition_number,
                           identify::limits_table(result.trajectory, ranges, names)));
}

}  // namespace eomgen::cli
