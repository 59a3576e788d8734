// `eomgen verify`: the symbolic equations evaluated at random states against the numeric
// runtime (RNEA, CRBA, the Coriolis matrix, the tip-wrench torques, the energies): the structured
// form for every robot, and the closed form too where it is derived.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/structured.hpp"

namespace eomgen::symbolic {

struct VerifyResult {
  struct Row {
    std::string form;      // "closed form" or "structured"
    std::string quantity;  // M, c, C, g, tau, J^T F, K, P
    double worst;          // the largest relative error over the samples
  };
  std::vector<Row> rows;  // per form, in the order above
  int samples = 0;
  double threshold = 1e-10;
  bool passed() const;
  const Row* find(const std::string& form, const std::string& quantity) const;
  std::string text(const std::string& robot) const;
};

/// The most joints verify() also derives the closed form for unless asked: 0.3 s at four joints,
/// up to half a minute at six.
constexpr int verify_closed_form_max_dof = closed_form_max_dof;

struct VerifyOptions {
  enum class ClosedForm { up_to_max_dof, always, never };
  ClosedForm closed_form = ClosedForm::up_to_max_dof;
  Progress progress;  // told each stage
};

/// Derives the structured form of `model` (and its closed form as options say) and compares them
/// with the runtime at `samples` random states.
VerifyResult verify(const model::Model& model, int samples, const VerifyOptions& options, unsigned seed = 1);
inline VerifyResult verify(const model::Model& model, int samples, unsigned seed = 1) {
  return verify(model, samples, VerifyOptions{}, seed);
}
/// The same for equations already derived (for instance, to show that a wrong one fails).
VerifyResult verify(const model::Model& model, const Equations& eq, int samples, unsigned seed = 1);
VerifyResult verify(const model::Model& model, const StructuredEquations& eq, int samples, unsigned seed = 1);

}  // namespace eomgen::symbolic
