#include "description/checks.hpp"
#include "description/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <tuple>
#include <algorithm>

#include "error.hpp"
#include "description/inertia.hpp"

namespace eomgen::description {

namespace {
std::string g(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

std::string warning_line(const model::Location& where, const std::string& field, const std::string& message) {
  return one_line(where.str() + ": warning: " + (field.empty() ? "" : field + ": ") + message);
}

std::string quote(const std::string& text) {
  if (text.size() > 60) return "'" + one_line(text.substr(0, 60)) + "...'";
  return "'" + one_line(text) + "'";
}

std::optional<std::string> magnitude_problem(double x) {
  if (!std::isfinite(x)) return "expected a finite number, found " + g(x);
  if (std::abs(x) > max_magnitude)
    return "expected a magnitude of at most " + g(max_magnitude) + " (the equations of motion would overflow), found " + g(x);
  return std::nullopt;
}

void Problems::add(const model::Location& where, const std::string& field, const std::string& message) {
  problems_.push_back({where, field, message});
}

void Problems::raise() const {
  if (problems_.empty()) return;
  // In the file's order, as a reader goes through them (a tree is found in another).
  std::vector<Problem> problems = problems_;
  std::stable_sort(problems.begin(), problems.end(), [](const Problem& a, const Problem& b) {
    return std::tie(a.where.file, a.where.line, a.where.column) < std::tie(b.where.file, b.where.line, b.where.column);
  });
  std::vector<std::string> details;
  for (std::size_t k = 1; k < problems.size() && k <= max_listed; ++k) {
    const Problem& p = problems[k];
    details.push_back(p.where.str() + ": error: " + (p.field.empty() ? "" : p.field + ": ") + p.message);
  }
  if (problems_.size() > max_listed + 1)
    details.push_back("... and " + std::to_string(problems_.size() - max_listed - 1) + " more errors");
  const Problem& first = problems.front();
  const std::string count =
      problems_.size() > 1 ? " (and " + std::to_string(problems_.size() - 1) + " more errors, below)" : "";
  throw DescriptionError(first.where, first.field, first.message + count, details);
}

std::optional<Eigen::Matrix3d> settle_inertia(const Eigen::Matrix3d& I, const model::Location& where,
                                              const std::string& field, const std::string& written,
                                              const LoadOptions& options, std::vector<std::string>& warnings,
                                              Problems& problems) {
  const InertiaCheck check = check_inertia(I);
  using Verdict = InertiaCheck::Verdict;
  if (check.verdict == Verdict::physical) return std::nullopt;
  const std::string found = written.empty() ? "one that " : written + ", which ";
  const std::string expected = "expected a physical inertia (symmetric, positive semi-definite, principal moments "
                               "satisfying the triangle inequality)";
  if (check.verdict == Verdict::invalid) {
    problems.add(where, field, expected + ", found " + found + check.problem);
    return std::nullopt;
  }
  if (!options.repair_inertia) {
    if (check.verdict == Verdict::indefinite)
      problems.add(where, field,
                   expected + ", found " + found + check.problem +
                       "; such a body can make M indefinite (--repair-inertia moves it to the nearest physical inertia)");
    else if (options.strict)
      problems.add(where, field, "expected a physical inertia (--strict), found " + found + check.problem);
    else
      warnings.push_back(warning_line(where, field,
                                      "the inertia " + check.problem + "; loaded as written (--repair-inertia moves it to the "
                                      "nearest physical inertia, --strict refuses it)"));
    return std::nullopt;
  }
  const double moved = (check.nearest - I).norm();
  char buf[200];
  std::snprintf(buf, sizeof buf, "; repaired: moved to the nearest physical inertia, a Frobenius distance of %.3g (%.3g%% of |I|)",
                moved, 100 * moved / I.norm());
  warnings.push_back(warning_line(where, field, "the inertia " + check.problem + buf));
  return check.nearest;
}

std::optional<std::string> axis_problem(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k)
    if (auto p = magnitude_problem(axis[k])) return *p;
  if (axis.stableNorm() < 1e-12)
    return "expected an axis of non-zero length (a direction), found " + g(axis[0]) + " " + g(axis[1]) + " " + g(axis[2]);
  return std::nullopt;
}

std::optional<ValueProblem> joint_values_problem(const JointValues& v) {
  const auto negative = [](const std::optional<double>& x) { return x && *x < 0; };
  if (negative(v.velocity)) return ValueProblem{"limits.velocity", "expected a value >= 0, found " + g(*v.velocity)};
  if (negative(v.effort)) return ValueProblem{"limits.effort", "expected a value >= 0, found " + g(*v.effort)};
  if (v.lower && v.upper && *v.lower > *v.upper)
    return ValueProblem{"limits", "expected lower <= upper, found lower " + g(*v.lower) + " > upper " + g(*v.upper)};
  if (v.viscous < 0) return ValueProblem{"friction.viscous", "expected a value >= 0, found " + g(v.viscous)};
  if (v.coulomb < 0) return ValueProblem{"friction.coulomb", "expected a value >= 0, found " + g(v.coulomb)};
  return std::nullopt;
}

namespace {
bool is_trigonometric(const std::string& f) { return f == "sin" || f == "cos" || f == "tan"; }

/// Why sin, cos or tan of x cannot be evaluated reliably (x beyond max_angle), or nothing.
std::optional<std::string> trigonometric_argument_problem(const std::string& f, double x) {
  if (std::abs(x) <= max_angle) return std::nullopt;
  return "the argument of " + f + " is " + g(x) + "; beyond " + g(max_angle) +
         ", its rounding to floating point moves it by more than 1e-10, and " + f + " of it is the rounding's";
}
}  // namespace

std::optional<std::string> angle_problem(double angle) {
  if (std::abs(angle) <= max_angle) return std::nullopt;
  return "expected an angle of at most " + g(max_angle) + " rad in magnitude (beyond, its rounding to floating point moves it by "
         "more than 1e-10 rad, and its sine and cosine are the rounding's), found " + g(angle);
}

// ---------------------------------------------------------------------------------------------
// Expression bounds: a recursive-descent reading of the grammar GiNaC's parser takes (sums,
// products, quotients, powers, signs, calls, parentheses), depth-bounded, estimating for every
// node the size of its exact value and, where it is a constant, its value as a double.

namespace {

constexpr const char* real_throughout = "every value on the way must be, as the generated code computes in real numbers";

struct Estimate {
  bool exact = false;            // an exact number (integers and fractions of them): it may grow
  bool symbolic = false;         // depends on a parameter
  double bits = 0;               // exact: about how many bits its numerator and denominator take
  std::optional<double> value;   // a constant's value in floating point
};

class Bounds {
 public:
  explicit Bounds(const std::string& text) : s_(text) {}
  std::optional<std::string> run() {
    try {
      expression(0);
      skip();
      if (i_ != s_.size()) throw Refused{"", true, ""};
    } catch (const Refused& r) {
      syntax_ = r.syntax;
      // GiNaC's parser would take more (lists in braces, for one), without bounds: refused here.
      if (r.syntax) return "expected a number or an expression over the parameters, found " + quote(s_);
      return r.why + ", found " + quote(s_) + r.detail;
    }
    return std::nullopt;
  }
  /// After run() refused: where the reading stopped, and whether for the grammar.
  std::size_t stopped() const { return i_; }
  bool syntax() const { return syntax_; }

 private:
  struct Refused {
    std::string why;     // what was expected
    bool syntax = false;
    std::string detail;  // after the text found
  };
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  void deeper(int depth) const {
    if (depth > max_expression_depth)
      throw Refused{"expected an expression nested at most " + std::to_string(max_expression_depth) +
                    " deep (parentheses, calls, signs, exponents)", false, ""};
  }
  static void check(const Estimate& e) {
    if (e.exact && e.bits > max_exact_bits)
      throw Refused{"expected an exact value of at most " + g(max_exact_bits) + " bits", false,
                    " (about " + g(e.bits) + " bits; a decimal number is computed in floating point)"};
    if (e.value && !std::isfinite(*e.value)) throw Refused{"expected a finite real number", false, " (which overflows a double)"};
  }
  /// A constant on the way that is not real: refused even where the value comes back real
  /// (sqrt(-1)^2), as the generated code computes in real numbers throughout.
  [[noreturn]] static void not_real(const std::string& what) {
    throw Refused{"expected a finite real number", false, " (" + what + " is not real; " + real_throughout + ")"};
  }
  static Estimate combine(const Estimate& a, const Estimate& b, const std::function<double(double, double)>& op) {
    Estimate r;
    r.symbolic = a.symbolic || b.symbolic;
    r.exact = a.exact && b.exact;
    r.bits = r.exact ? a.bits + b.bits + 1 : 0;
    if (a.value && b.value) r.value = op(*a.value, *b.value);
    check(r);
    return r;
  }

  // `depth` counts what nests: parentheses, calls, signs and exponents.
  Estimate expression(int depth) {
    Estimate e = term(depth);
    for (;;) {
      if (eat('+')) e = combine(e, term(depth), [](double x, double y) { return x + y; });
      else if (eat('-')) e = combine(e, term(depth), [](double x, double y) { return x - y; });
      else return e;
    }
  }
  Estimate term(int depth) {
    Estimate e = unary(depth);
    for (;;) {
      if (eat('*')) unsigned_after('*'), e = combine(e, unary(depth), [](double x, double y) { return x * y; });
      else if (eat('/')) unsigned_after('/'), e = combine(e, unary(depth), [](double x, double y) { return y == 0 ? x : x / y; });
      else return e;
    }
  }
  /// GiNaC's parser reads a sign right after *, / or ^ as applying to all that follows (1/-2+3
  /// is 1/(-2+3), and 3^+2+1 is 3^3): refused rather than read otherwise than it is written.
  void unsigned_after(char op) {
    skip();
    if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+'))
      throw Refused{std::string("expected parentheses around a signed operand after '") + op +
                        "' (the expression parser would apply the sign to all that follows: 1/-2+3 reads as 1/(-2+3)); "
                        "write 1/(-2)+3 or 2^(-2)",
                    false, ""};
  }
  Estimate unary(int depth) {
    deeper(depth);
    if (eat('-')) {
      Estimate e = unary(depth + 1);
      if (e.value) e.value = -*e.value;
      return e;
    }
    if (eat('+')) return unary(depth + 1);
    return power(depth);
  }
  Estimate power(int depth) {
    Estimate base = primary(depth);
    if (!eat('^')) return base;
    unsigned_after('^');
    const Estimate exponent = unary(depth + 1);
    Estimate r;
    r.symbolic = base.symbolic || exponent.symbolic;
    if (exponent.value) {
      const double n = std::abs(*exponent.value);
      if (base.symbolic && n > max_symbolic_exponent)
        throw Refused{"expected an exponent of at most " + g(max_symbolic_exponent) + " on an expression over the parameters",
                      false, " (the exponent is " + g(*exponent.value) + ")"};
      r.exact = base.exact && exponent.exact;
      r.bits = r.exact ? base.bits * std::max(1.0, n) : 0;
      if (base.value) r.value = std::pow(*base.value, *exponent.value);
      if (r.value && std::isnan(*r.value)) not_real("(" + g(*base.value) + ")^" + g(*exponent.value));  // (-8)^(1/3)
    }
    check(r);
    return r;
  }
  Estimate primary(int depth) {
    skip();
    if (i_ >= s_.size()) throw Refused{"", true, ""};
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      const Estimate e = expression(depth + 1);
      if (!eat(')')) throw Refused{"", true, ""};
      return e;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const std::size_t start = i_;
      bool is_float = false;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.'))
        is_float |= s_[i_++] == '.';
      if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
        is_float = true;
        ++i_;
        if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
        double exponent = 0;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
          exponent = std::min(1e9, 10 * exponent + (s_[i_++] - '0'));
        // GiNaC scales the digits by the power of ten exactly before it rounds: 1e-666666666
        // would take longer than any robot is worth, 0e3333333333 all memory.
        if (exponent > max_decimal_exponent)
          throw Refused{"expected a decimal exponent of at most " + g(max_decimal_exponent) +
                            " in magnitude (beyond, a double overflows or underflows)",
                        false, ""};
      }
      const std::string literal = s_.substr(start, i_ - start);
      Estimate e;
      e.exact = !is_float;  // GiNaC reads a decimal point or an exponent as a float, of fixed size
      e.bits = e.exact ? 3.33 * static_cast<double>(literal.size()) : 0;
      e.value = std::strtod(literal.c_str(), nullptr);
      check(e);
      return e;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
      const std::string name = s_.substr(start, i_ - start);
      if (!eat('(')) {
        Estimate e;
        if (name == "pi") e.value = std::acos(-1.0);
        else e.symbolic = true;
        return e;
      }
      // GiNaC's parser dereferences a null pointer on a function called without an argument.
      if (eat(')')) throw Refused{"expected an argument in " + name + "()", false, ""};
      std::vector<Estimate> args;
      do args.push_back(expression(depth + 1));
      while (eat(','));
      if (!eat(')')) throw Refused{"", true, ""};
      Estimate e;
      for (const auto& a : args) e.symbolic |= a.symbolic;
      if (args.size() == 1 && args[0].value && is_trigonometric(name))
        if (const auto problem = trigonometric_argument_problem(name, *args[0].value))
          throw Refused{"expected the argument of " + name + " to be at most " + g(max_angle) + " in magnitude", false,
                        " (" + *problem + ")"};
      if (args.size() == 1 && args[0].value) e.value = apply(name, *args[0].value);
      if (e.value && std::isnan(*e.value)) not_real(name + "(" + g(*args[0].value) + ")");  // sqrt(-1), asin(2)
      check(e);
      return e;
    }
    throw Refused{"", true, ""};
  }
  static std::optional<double> apply(const std::string& f, double x) {
    if (f == "sin") return std::sin(x);
    if (f == "cos") return std::cos(x);
    if (f == "tan") return std::tan(x);
    if (f == "asin") return std::asin(x);
    if (f == "acos") return std::acos(x);
    if (f == "atan") return std::atan(x);
    if (f == "sqrt") return std::sqrt(x);
    if (f == "exp") return std::exp(x);
    if (f == "log") return std::log(x);
    if (f == "abs") return std::abs(x);
    return std::nullopt;
  }

  const std::string& s_;
  std::size_t i_ = 0;
  bool syntax_ = false;
};

}  // namespace

std::optional<PartProblem> part_problem(const model::ex& e, const GiNaC::exmap& values) {
  const auto value_of = [&](const model::ex& part) -> std::optional<GiNaC::ex> {
    if (GiNaC::is_a<GiNaC::numeric>(part)) return part;
    try {
      return part.subs(values).evalf();
    } catch (const std::exception&) {
      return std::nullopt;  // a pole: the value of the whole says so
    }
  };
  const auto text_of = [](const model::ex& part) {
    std::ostringstream os;
    os << part;
    return os.str();
  };
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    const std::optional<GiNaC::ex> value = value_of(*it);
    if (!value || !GiNaC::is_a<GiNaC::numeric>(*value)) continue;
    const GiNaC::numeric& z = GiNaC::ex_to<GiNaC::numeric>(*value);
    if (!z.is_real()) {
      std::ostringstream at;
      // A complex number whose imaginary part is an exact 0 prints as a real one: spelled out.
      at << z.real() << (z.imag().is_negative() ? "-" : "+") << GiNaC::abs(z.imag()) << "*I";
      const bool constant = GiNaC::is_a<GiNaC::numeric>(*it);
      return PartProblem{"expected a finite real number", text_of(*it) + (constant ? " is the complex number " : " is ") + at.str() +
                                                              (constant ? "" : " at the parameters' defaults") + ", not real; " +
                                                              real_throughout};
    }
    // sin(a) at a = 1e100: GiNaC folds sin of a float it cannot reduce to 0.
    if (!GiNaC::is_a<GiNaC::function>(*it)) continue;
    const std::string f = GiNaC::ex_to<GiNaC::function>(*it).get_name();
    if (!is_trigonometric(f)) continue;
    const std::optional<GiNaC::ex> argument = value_of(it->op(0));
    if (!argument || !GiNaC::is_a<GiNaC::numeric>(*argument) || !GiNaC::ex_to<GiNaC::numeric>(*argument).is_real()) continue;
    if (const auto problem = trigonometric_argument_problem(f, GiNaC::ex_to<GiNaC::numeric>(*argument).to_double()))
      return PartProblem{"expected the argument of " + f + " to be at most " + g(max_angle) + " in magnitude",
                         text_of(*it) + " at the parameters' defaults: " + *problem};
  }
  return std::nullopt;
}

std::optional<std::string> expression_problem(const std::string& text) {
  if (text.size() > max_expression_length)
    return "expected an expression of at most " + std::to_string(max_expression_length) + " characters, found " +
           std::to_string(text.size()) + " characters (" + quote(text) + ")";
  return Bounds(text).run();
}

const std::set<std::string>& expression_functions() {
  static const std::set<std::string> names = {"sin", "cos", "tan", "asin", "acos", "atan", "sqrt", "exp", "log", "abs"};
  return names;
}

std::optional<ExpressionProblem> expression_problem_at(const std::string& text) {
  if (text.size() > max_expression_length) return ExpressionProblem{false, *expression_problem(text), 0};
  Bounds bounds(text);
  const std::optional<std::string> message = bounds.run();
  if (!message) return std::nullopt;
  return ExpressionProblem{bounds.syntax(), *message, std::min(bounds.stopped(), text.size())};
}

// ---------------------------------------------------------------------------------------------

double AngleSnapper::snap(double angle, const model::Location& where, const std::string& field,
                          std::vector<std::string>& warnings) {
  if (!std::isfinite(angle)) return angle;
  const double quarter = std::acos(-1.0) / 2;
  const double k = std::round(angle / quarter);
  const double off = std::abs(angle - k * quarter);
  if (off < model::right_angle_tolerance || std::abs(k) > 8) return angle;
  if (tolerance_) {
    if (off >= *tolerance_) return angle;
    const long quarters = std::lround(k);
    const std::string multiple = quarters == 0                ? std::string("0")
                                 : quarters % 2 == 0          ? (quarters == 2 ? "" : quarters == -2 ? "-" : std::to_string(quarters / 2) + "*") + std::string("pi")
                                 : (quarters == 1 ? "" : quarters == -1 ? "-" : std::to_string(quarters) + "*") + std::string("pi/2");
    warnings.push_back(warning_line(where, field, "snapped " + model::shortest_decimal(angle) + " to " + multiple +
                                                      " (--snap-angles " + g(*tolerance_) + ")"));
    return k * quarter;
  }
  if (off < angle_hint_tolerance && near_++ == 0) first_where_ = where, first_field_ = field, first_value_ = angle;
  return angle;
}

model::ex AngleSnapper::snap(const model::ex& angle, const model::Location& where, const std::string& field,
                             std::vector<std::string>& warnings) {
  if (!GiNaC::is_a<GiNaC::numeric>(angle) || !GiNaC::ex_to<GiNaC::numeric>(angle).is_real()) return angle;
  const double x = GiNaC::ex_to<GiNaC::numeric>(angle).to_double();
  const double snapped = snap(x, where, field, warnings);
  if (snapped == x) return angle;
  return GiNaC::numeric(static_cast<long>(std::round(snapped / (std::acos(-1.0) / 2))), 2) * GiNaC::Pi;
}

void AngleSnapper::finish(std::vector<std::string>& warnings) const {
  if (near_ == 0) return;
  warnings.push_back(warning_line(
      first_where_, first_field_,
      std::to_string(near_) + (near_ == 1 ? " angle is" : " angles are") + " within " + g(angle_hint_tolerance) +
          " of a multiple of pi/2 but not exact (this one is " + model::shortest_decimal(first_value_) +
          "); --snap-angles " + g(angle_hint_tolerance) + " makes them exact (smaller equations and headers)"));
}

// ---------------------------------------------------------------------------------------------

namespace {
/// A body's numbers (and its frame's origin `p`, stated in the same frame as the body's parent).
void check_body_values(const model::Body& body, const model::Vec3* origin, const GiNaC::exmap& values,
                       const Place& place) {
  const auto at = [&](double x, const std::string& what) {
    if (auto p = magnitude_problem(x)) throw DescriptionError(place.where, place.field, what + ": " + *p);
  };
  double mass = 0;
  Eigen::Vector3d com, p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia;
  try {
    mass = model::evaluate(body.mass, values);
    com = model::evaluate_vec3(body.com, values);
    inertia = model::evaluate_mat3(body.inertia, values);
    if (origin) p = model::evaluate_vec3(*origin, values);
  } catch (const std::domain_error& e) {
    throw DescriptionError(place.where, place.field, std::string("a value of the link ") + e.what());
  }
  at(mass, "the mass");
  for (int k = 0; k < 3; ++k) {
    at(com[k], "the centre of mass");
    at(mass * com[k], "the mass times the centre of mass");
    at(p[k], "the joint's origin");
  }
  // The rotational inertia about the joint frame, as the spatial inertia holds it.
  const Eigen::Matrix3d about_frame = inertia + mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
  for (int k = 0; k < 9; ++k) at(about_frame.data()[k], "the inertia about the joint frame");
}
}  // namespace

void check_model_values(const model::Model& model, const std::vector<Place>& links, const std::optional<Place>& base) {
  const GiNaC::exmap values = model.defaults();
  for (std::size_t i = 0; i < model.joints.size(); ++i)
    check_body_values(model.joints[i].link, &model.joints[i].origin.p, values, links[i]);
  if (model.floating_base && base) check_body_values(model.base, nullptr, values, *base);
}

}  // namespace eomgen::description
