// A generated header's functions by name, over dynamic sizes, as its test hands them to the checks.
// tests/generated/bind.hpp, written from the header's signatures (eomgen::emit::binding_header()),
// defines ns::bound_functions<double>() with every function the header defines. The checks take
// them by name (header_functions, controller_functions), and the header's test fails for any
// function that none took: a function added to the signatures has no test until a check takes it.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "support/controller_check.hpp"
#include "support/header_check.hpp"
#include "support/momentum_check.hpp"

namespace eomgen::testing {

/// One function of a generated header at double.
struct BoundFunction {
  std::string name;                   // the header's name of it
  bool per_frame = false;             // one function per tip frame, the frame its first argument
  std::vector<std::string> results;   // the results' names, in order (a struct's members)
  /// The results at (frame, inputs), the inputs in the signature's order, the results as
  /// matrices (a scalar 1 x 1, a vector n x 1).
  std::function<std::vector<Mat>(int frame, const std::vector<Vec>& inputs)> call;
  std::vector<int> input_sizes;       // each input's entries, in order
};

inline Mat as_mat(double x) { return Mat::Constant(1, 1, x); }
template <class Derived>
Mat as_mat(const Eigen::MatrixBase<Derived>& m) {
  return m;
}

template <class F, int... K>
std::vector<Mat> at_frame(int frame, F& f, std::integer_sequence<int, K...>) {
  std::vector<Mat> out;
  const bool found = ((frame == K ? (out = f(std::integral_constant<int, K>{}), true) : false) || ...);
  if (!found) throw std::out_of_range("at_frame: no tip frame " + std::to_string(frame));
  return out;
}

/// f(std::integral_constant<int, frame>) for frame in [0, N): a per-frame function's run-time
/// frame to the header's template argument.
template <int N, class F>
std::vector<Mat> at_frame(int frame, F&& f) {
  return at_frame(frame, f, std::make_integer_sequence<int, N>{});
}

/// The entries of `parts` (matrices column by column, scalars) one after another, as a batch
/// function's column holds a state's results (bind.hpp's EOMGEN_BIND_BATCHES).
template <class S, class... Parts>
Eigen::Matrix<S, Eigen::Dynamic, 1> flat(const Parts&... parts) {
  std::vector<S> entries;
  const auto add = [&](const auto& part) {
    if constexpr (std::is_arithmetic<std::decay_t<decltype(part)>>::value) {
      entries.push_back(part);
    } else {
      for (Eigen::Index j = 0; j < part.cols(); ++j)
        for (Eigen::Index i = 0; i < part.rows(); ++i) entries.push_back(part(i, j));
    }
  };
  (add(parts), ...);
  return Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>(entries.data(), Eigen::Index(entries.size()));
}

/// max over the columns j of a batch's result `out` of |out.col(j) - scalar(j)| / max(1, |scalar(j)|):
/// how far the batch is from the scalar function at state j. Infinite where the sizes differ.
template <class Out, class F>
double batch_error(const Out& out, F scalar) {
  double worst = 0;
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    const auto want = scalar(j);
    if (want.size() != out.rows()) return std::numeric_limits<double>::infinity();
    const double scale = std::max(1.0, double(want.template cast<double>().norm()));
    const double e = double((out.col(j).template cast<double>() - want.template cast<double>()).norm()) / scale;
    if (std::isnan(e)) return e;
    worst = std::max(worst, e);
  }
  return worst;
}

/// The functions of one header, which the checks take by name.
class BoundFunctions {
 public:
  BoundFunctions(std::vector<BoundFunction> functions, int num_frames);
  /// The function `name`, marked as taken; nullptr where the header does not define it.
  const BoundFunction* take(const std::string& name);
  /// The functions that no check took, in the header's order.
  std::vector<std::string> untaken() const;
  int num_frames() const { return num_frames_; }

 private:
  std::vector<BoundFunction> functions_;
  std::vector<bool> taken_;
  int num_frames_;
};

/// Every function of `a` against its namesake in `b` (the same header bound at a Params and at the
/// Prepared of it) at `states` seeded random inputs, every frame: the largest difference of each,
/// relative to max(1, |a's result|), by name. A floating base's quaternion is made unit.
std::vector<std::pair<std::string, double>> differences(const std::vector<BoundFunction>& a, const std::vector<BoundFunction>& b,
                                                        int num_frames, bool floating_base, int states);

/// The dynamics' functions (check_header_against_runtime) from the bound ones.
HeaderFunctions header_functions(BoundFunctions& bound);
/// A controller's functions (check_controller_functions) from the bound ones, but the limits and
/// the float instantiation, which the header's test fills in.
ControllerFunctions controller_functions(BoundFunctions& bound);
/// The momentum and contact functions (check_momentum_functions) from the bound ones.
MomentumFunctions momentum_functions(BoundFunctions& bound);
/// regressor and base_regressor (check_regressor_against_runtime) from the bound functions of
/// --regressor (EOMGEN_BIND_REGRESSOR) into `r`, whose parameters the header's test fills in.
void take_regressor_functions(BoundFunctions& bound, RegressorFunctions& r);

}  // namespace eomgen::testing
