// The checks both readers (YAML and URDF) apply to what they read, so that a file one of them
// refuses is refused by the other too, and `convert` never writes a YAML eomgen refuses. Each
// check says what is wrong, or throws a DescriptionError at the place given.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "description/options.hpp"
#include "model/model.hpp"

namespace eomgen::description {

/// "file:line:column: warning: field: message", one line.
std::string warning_line(const model::Location& where, const std::string& field, const std::string& message);

/// Text found in a file, for a message: in single quotes, bytes that are not printable escaped
/// (\n, \x00), cut after 60 characters, so a message stays one readable line.
std::string quote(const std::string& text);

/// The largest magnitude a number that enters the dynamics may have. Products of a few such
/// numbers (m L^2 qd^2) stay far from overflow; no robot has a mass or a length near it.
constexpr double max_magnitude = 1e30;
/// Why x cannot be a value the dynamics use (not finite, or beyond max_magnitude), or nothing.
std::optional<std::string> magnitude_problem(double x);

/// The errors of one description, gathered so that one run reports them all: the first becomes
/// the DescriptionError, the others its details ("file:line:column: error: field: message"),
/// up to max_listed of them.
class Problems {
 public:
  static constexpr std::size_t max_listed = 50;
  void add(const model::Location& where, const std::string& field, const std::string& message);
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  /// Throws them, if any.
  void raise() const;

 private:
  struct Problem {
    model::Location where;
    std::string field, message;
  };
  std::vector<Problem> problems_;
};

/// The policy for an inertia tensor read at `where` (inertia.hpp's verdicts): physical, it is
/// kept; non-physical, it loads as written with a warning (a problem under options.strict);
/// indefinite or invalid, a problem. Under options.repair_inertia, a non-physical or indefinite
/// one is moved to the nearest physical inertia (returned, with a warning saying how far).
/// `written`: the values as the file has them, for the message ("" when the place says enough).
std::optional<Eigen::Matrix3d> settle_inertia(const Eigen::Matrix3d& I, const model::Location& where,
                                              const std::string& field, const std::string& written,
                                              const LoadOptions& options, std::vector<std::string>& warnings,
                                              Problems& problems);

/// A direction read as three numbers: finite, not zero; its norm computed without overflow.
std::optional<std::string> axis_problem(const Eigen::Vector3d& axis);

/// Joint limits (velocity and effort >= 0, lower <= upper) and friction (>= 0).
struct JointValues {
  std::optional<double> lower, upper, velocity, effort;
  double viscous = 0, coulomb = 0;
};
struct ValueProblem {
  std::string field;  // relative to the joint: "limits.lower", "friction.viscous"
  std::string message;
};
std::optional<ValueProblem> joint_values_problem(const JointValues& values);


/// Bounds on an expression's text before any parser sees it (GiNaC's parser recurses once per
/// nesting level; its arithmetic is exact): at most max_expression_length characters, nesting
/// at most max_expression_depth deep, no exact intermediate result beyond max_exact_bits bits
/// (2^(2^40) would take forever), no decimal exponent beyond max_decimal_exponent (1e-666666666
/// too), no constant part that overflows a double, and a power of an
/// expression over the parameters at most max_symbolic_exponent (it may be expanded). The
/// message (expected, found) when the text is refused, or nothing.
constexpr std::size_t max_expression_length = 1000;
constexpr int max_expression_depth = 50;
constexpr double max_exact_bits = 1e5;
constexpr double max_symbolic_exponent = 16;
constexpr double max_decimal_exponent = 400;  // of a number written 1.5e-3: a double's range and a little more
std::optional<std::string> expression_problem(const std::string& text);

/// The largest magnitude of an angle (rpy, DH alpha and theta, an offset) and of the argument of
/// sin, cos or tan in an expression. Beyond it, the rounding of the value to floating point
/// moves it by more than 1e-10 (a double's spacing is 1.2e-10 at 1e6; at 1e16 it is 2), and its
/// sine and cosine would be the rounding's, not the value written: GiNaC made sin(1e100) 0 (it
/// is -0.37; sin of the double nearest 1e100, -0.38). No robot has an angle near it.
constexpr double max_angle = 1e6;
/// "expected an angle of at most 1e+06 rad in magnitude (...), found X", or nothing.
std::optional<std::string> angle_problem(double angle);

/// What is wrong with a part of an expression as read (GiNaC's form of it) at `values` (the
/// parameters' defaults): a part that is not real ("sqrt(L) is 0+1*I at the parameters'
/// defaults, not real; ..."), or sin, cos or tan of an argument beyond max_angle. With
/// expression_problem, which refuses the same of constants on the way (sqrt(-1)^2, asin(2),
/// sin(1e100)), every value the generated code computes is real and reliable at the defaults.
struct PartProblem {
  std::string expected;  // "expected a finite real number"
  std::string detail;    // what is wrong, after the text found
};
std::optional<PartProblem> part_problem(const model::ex& e, const GiNaC::exmap& values);

/// The hint or the snap for an angle read at `where`: with options.snap_angles, a value within
/// that many radians of a multiple of pi/2 (and not already within model::right_angle_tolerance,
/// which model::snap_right_angle snaps silently) becomes that multiple, with a warning; without it,
/// such values (within 1e-3) are counted for one hint at the end.
class AngleSnapper {
 public:
  explicit AngleSnapper(const LoadOptions& options) : tolerance_(options.snap_angles) {}
  /// The angle, snapped or as it was.
  double snap(double angle, const model::Location& where, const std::string& field, std::vector<std::string>& warnings);
  model::ex snap(const model::ex& angle, const model::Location& where, const std::string& field,
                 std::vector<std::string>& warnings);
  /// The hint, once, when near-multiples were seen and not snapped.
  void finish(std::vector<std::string>& warnings) const;

 private:
  std::optional<double> tolerance_;
  int near_ = 0;
  model::Location first_where_;
  std::string first_field_;
  double first_value_ = 0;
};
constexpr double angle_hint_tolerance = 1e-3;

/// After reading: every number of every link the dynamics use (mass, mass times centre of mass,
/// the inertia about the joint frame, the joint's origin) is finite and within bounds, derived
/// ones included (a centre of mass of 1e20 m squares past max_magnitude). `links[i]` places the
/// i-th joint's link in the reader's terms (where, and the field of its body); `base` the
/// floating base's body (checked when given and the model has a floating base).
struct Place {
  model::Location where;
  std::string field;
};
void check_model_values(const model::Model& model, const std::vector<Place>& links,
                        const std::optional<Place>& base = std::nullopt);

}  // namespace eomgen::description
