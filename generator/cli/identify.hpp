// `eomgen identify` and `eomgen excite`: the base parameters fitted to a log, and a trajectory
// worth logging. Everything is computed before anything is written: a bad log or option leaves
// no file behind.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "identify/excite.hpp"
#include "model/model.hpp"

namespace eomgen::cli {

struct IdentifyArguments {
  std::string data;           // the log (CSV)
  std::string format = "text";  // text or json
  std::string output;         // -o: the description with the identified values ("" none)
  bool physical = false;      // fit physically consistent standard parameters only
  std::optional<double> cutoff;  // --cutoff: the low-pass filter's (Hz) where rates are estimated
  std::string weights = "joint";  // --weights: joint (1/sigma per joint) or none
  std::string plot;      // --plot: FILE.pdf or FILE.png, measured against predicted torque per joint ("" none)
  std::string validate;  // --validate: a fraction in (0, 1) of the log held out at its end, or a second log ("" none)
  std::vector<std::string> friction_terms;  // --friction: viscous, coulomb, offset
  identify::FrictionOptions friction;        // --coulomb-scale; the terms set from friction_terms
};

/// Fits the base parameters of `model` to the log and prints the fit on stdout; with an output,
/// writes the description with the values the log determines and says on stderr which it does not
/// (with `physical`, every body of the physically consistent fit).
void run_identify(const model::Model& model, const IdentifyArguments& arguments);

struct ExciteArguments {
  std::string output;  // -o: the CSV to write
  identify::ExciteOptions options;
  /// --max-velocity, --max-acceleration: empty (the description's limits), one value for every
  /// joint or one per joint.
  std::vector<double> max_velocity, max_acceleration;
};

/// Writes the exciting trajectory of `model`'s joints and prints the condition number reached
/// and how much of each joint's limits it uses.
void run_excite(const model::Model& model, const ExciteArguments& arguments);

}  // namespace eomgen::cli
