// `eomgen verify`: the symbolic equations evaluated at random states against the numeric
// runtime (RNEA, CRBA, the Coriolis matrix, the energies).
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"
#include "symbolic/closed_form.hpp"

namespace eomgen::symbolic {

struct VerifyResult {
  struct Row {
    std::string quantity;
    double worst;  // the largest relative error over the samples
  };
  std::vector<Row> rows;
  int samples = 0;
  double threshold = 1e-10;
  bool passed() const;
  std::string text(const std::string& robot) const;
};

/// The most joints verify() derives the closed form for (about a second at six joints; the
/// structured form for longer chains is not written yet).
constexpr int verify_max_dof = 6;

/// Derives the closed form of `model` and compares it with the runtime at `samples` random states.
/// Throws std::invalid_argument above verify_max_dof joints.
VerifyResult verify(const model::Model& model, int samples, unsigned seed = 1);
/// The same for equations already derived (for instance, to show that a wrong one fails).
VerifyResult verify(const model::Model& model, const symbolic::Equations& eq, int samples, unsigned seed = 1);

}  // namespace eomgen::symbolic
