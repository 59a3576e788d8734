#include "cli/identify.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <iostream>

#include "cli/output.hpp"
#include "cli/pdflatex.hpp"
#include "emit/yaml_writer.hpp"
#include "emit/escape.hpp"
#include "emit/torque_plot.hpp"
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

/// What the fit takes friction to be, where it fits any: "Coulomb friction fitted as f_c
/// tanh(qd / 0.001) ..."; "" without friction columns.
std::string friction_note(const identify::BaseRegressor& base, double coulomb_scale) {
  using Kind = symbolic::StandardParameter::Kind;
  bool coulomb = false, offset = false;
  for (const symbolic::StandardParameter& p : base.standard) {
    coulomb = coulomb || p.kind == Kind::coulomb;
    offset = offset || p.kind == Kind::offset;
  }
  std::string note;
  if (coulomb)
    note = coulomb_scale > 0 ? fmt::format("Coulomb friction fitted as f_c tanh(qd / {:g}) (rad/s or m/s): sign(qd) smoothed near rest "
                                           "(--coulomb-scale)",
                                           coulomb_scale)
                             : "Coulomb friction fitted as f_c sign(qd)";
  if (offset) note += std::string(note.empty() ? "" : "; ") + "a constant torque offset fitted per joint";
  return note;
}

/// What identify -o wrote: whether it keeps the fit, and what of it the log determined.
std::string kept_text(const std::string& output, const identify::KeptFit& kept, const std::vector<std::string>& labels) {
  std::string out;
  if (kept.reproduces) {
    out += fmt::format("eomgen identify: {}: keeps the fit: its base parameters are the fit's (to {:.1e})\n", output, kept.beta_error);
  } else {
    std::string joints;
    for (Eigen::Index i = 0; i < kept.torque_difference_rms.size(); ++i)
      joints += fmt::format("{} {} {:.3g} ({:.2g}% of its torque RMS)", i ? "," : "", labels[static_cast<std::size_t>(i)],
                            kept.torque_difference_rms(i), 100 * kept.torque_difference_rms(i) / std::max(kept.tau_rms(i), 1e-300));
    out += fmt::format("eomgen: warning: {}: no physically consistent description found with the fit's base parameters (to "
                       "1e-9 of the largest; the nearest written is {:.1e} from them); written: the consistent one whose "
                       "torques are nearest the fit's, which differ from them by RMS{}\n",
                       output, kept.beta_error, joints);
  }
  const auto list = [&](const std::vector<model::Text>& names, const std::string& what) {
    if (!names.empty()) out += fmt::format("eomgen identify: {}: {} {}: {}\n", output, names.size(), what, join(names));
  };
  list(kept.determined, "from the log, each alone a base parameter");
  list(kept.combined, "from the log's combinations, split as near the description as physical consistency allows");
  list(kept.described, "from the description (no effect on the torques)");
  list(kept.moved, "moved from the description's only to keep their bodies physical (no effect on the torques)");
  return out;
}

/// On a terminal, for a log long enough to take a while: the samples done so far, on one line
/// that is rewritten and then cleared.
identify::Progress terminal_progress(Eigen::Index samples) {
  if (samples < 100000 || isatty(STDERR_FILENO) == 0) return {};
  return [last = Eigen::Index{-1}](Eigen::Index done, Eigen::Index total) mutable {
    const Eigen::Index percent = 100 * done / std::max<Eigen::Index>(total, 1);
    if (percent == last) return;
    last = percent;
    std::cerr << (done < total ? fmt::format("\reomgen identify: {} of {} samples ({}%)", done, total, percent) : "\r\033[K")
              << std::flush;
  };
}

}  // namespace

void run_identify(const model::Model& model, const IdentifyArguments& arguments) {
  // --plot's tools, before any work.
  const std::string plot_extension = std::filesystem::path(arguments.plot).extension().string();
  if (!arguments.plot.empty()) {
    if (plot_extension != ".pdf" && plot_extension != ".png")
      throw UsageError("--plot", fmt::format("expected a file name ending in .pdf or .png, found {}", arguments.plot));
    check_latex_tools();
    if (plot_extension == ".png") check_png_tools();
  }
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
  identify::FrictionOptions friction = arguments.friction;
  for (const std::string& term : arguments.friction_terms) (term == "viscous" ? friction.viscous : term == "coulomb" ? friction.coulomb : friction.offset) = true;
  // --validate: the log's last part held out, or a second log, read (and its rates estimated)
  // before anything is derived, so that its errors come first.
  std::optional<identify::Log> held_out;
  if (!arguments.validate.empty()) {
    double fraction = 0;
    const char* end = arguments.validate.c_str() + arguments.validate.size();
    const auto [stop, ec] = std::from_chars(arguments.validate.c_str(), end, fraction);
    if (ec == std::errc() && stop == end) {
      if (!(fraction > 0 && fraction < 1))
        throw UsageError("--validate", fmt::format("expected a fraction between 0 and 1 (or a log's file name), found {}", arguments.validate));
      const auto held = static_cast<Eigen::Index>(std::llround(fraction * log.samples()));
      if (held < 1 || held >= log.samples())
        throw UsageError("--validate", fmt::format("{} of {} samples leaves no samples to {}", arguments.validate, log.samples(),
                                                   held < 1 ? "validate on" : "fit"));
      held_out = identify::log_part(log, log.samples() - held, held);
      log = identify::log_part(log, 0, log.samples() - held);
    } else {
      identify::Log second = identify::read_log(arguments.validate, columns);
      if (!second.has_qd || !second.has_qdd) second = identify::estimate_rates(second, arguments.cutoff).log;
      held_out = std::move(second);
    }
  }
  const identify::BaseRegressor base = identify::base_regressor_function(model, friction);
  identify::PhysicalConstraint constraint;
  if (arguments.physical) constraint = {base.K, base.standard, identify::standard_parameter_values(model, base.standard)};
  identify::FitOptions options;
  options.weighted = arguments.weights != "none";
  options.progress = terminal_progress(log.samples());
  const identify::IdentifyResult result =
      identify::identify(log, base.evaluate, base.names, base.expressions, arguments.physical ? &constraint : nullptr, options);

  std::vector<model::Text> joints;   // each joint's name; a floating base's entries as tau's columns
  std::vector<std::string> labels;   // the same for a terminal
  for (std::size_t k = 0; k < columns.v_names.size(); ++k) {
    joints.emplace_back(columns.v_names[k].empty() ? "tau" + std::to_string(k + 1) : columns.v_names[k]);
    labels.push_back(emit::escape::terminal(joints.back()));
  }
  std::optional<identify::Validation> validation;
  if (held_out) validation = identify::validate(*held_out, base.evaluate, result.value);
  std::string plot;
  if (!arguments.plot.empty()) {
    const identify::Log& shown_log = held_out ? *held_out : log;
    const std::string pdf = compile_latex(emit::torque_plot_latex(joints, shown_log.t, shown_log.tau,
                                                                  identify::predicted_torques(shown_log, base.evaluate, result.value),
                                                                  model::Text(shown_log.file)));
    plot = plot_extension == ".png" ? pdf_to_png(pdf) : pdf;
  }
  const identify::Validation* shown = validation ? &*validation : nullptr;
  const std::string text =
      arguments.format == "json" ? identify::identify_json(result, shown) : identify::identify_text(result, labels, shown);

  // The description written: every standard parameter of a consistent pi, the physical fit's or
  // (without --physical) the one that keeps the fit's beta nearest the description.
  identify::AppliedParameters applied;
  identify::KeptFit kept;
  std::string yaml;
  if (!arguments.output.empty()) {
    model::Model identified = model;
    std::vector<int> every(base.standard.size());
    for (std::size_t j = 0; j < every.size(); ++j) every[j] = static_cast<int>(j);
    if (arguments.physical) {
      applied = identify::apply_identified(identified, base.standard, every, result.standard_value);
    } else {
      kept = identify::keep_fit(result, {base.K, base.standard, identify::standard_parameter_values(model, base.standard)});
      applied = identify::apply_identified(identified, base.standard, every, kept.pi);
    }
    yaml = emit::write_yaml(identified);
  }

  if (!estimated.empty()) std::cerr << "eomgen identify: " << estimated << "\n";
  if (const std::string note = friction_note(base, friction.coulomb_scale); !note.empty()) std::cerr << "eomgen identify: " << note << "\n";
  for (const std::string& warning : result.warnings) std::cerr << "eomgen: warning: " << warning << "\n";
  if (!arguments.plot.empty()) write_atomically(arguments.plot, plot);
  if (!arguments.output.empty()) {
    write_atomically(arguments.output, yaml);
    for (const std::string& warning : applied.warnings)
      std::cerr << "eomgen: warning: " << arguments.output << ": " << warning << "\n";
    if (!applied.not_written.empty())
      std::cerr << "eomgen identify: " << arguments.output << ": fitted but not written (a description has no torque offset): "
                << join(applied.not_written) << "\n";
    if (!arguments.physical) std::cerr << kept_text(arguments.output, kept, labels);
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
