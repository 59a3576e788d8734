// MuJoCo as a second oracle for a model read from MJCF: the runtime (which `verify` proves the
// symbolic equations against) compared with MuJoCo's own dynamics of the same file at random
// states: the mass matrix (mj_fullM of qM after mj_forward), the bias forces c + g (qfrc_bias)
// and the inverse dynamics (mj_inverse), with constraints (contacts, limits, equality
// constraints) and passive forces (damping, springs) disabled, as eomgen's M, c, g and tau
// have none of them.
//
// eomgen's coordinates map to MuJoCo's (docs/description-format.md): a hinge or slide joint's q
// is its qpos; a floating base's q = (p, x, y, z, w) is qpos's (p, w, x, y, z); its v = (omega_b,
// v_b), both in the body frame {b}, is qvel's (R v_b, omega_b), MuJoCo's linear velocity being in
// the world. So qvel = J v, with J's base block [[0, R], [I, 0]] and a coupled joint's row its
// multiplier in its source's column; qacc = J vd + (R (omega_b x v_b), 0); and eomgen's M and
// tau are J^T times MuJoCo's, its c + g (tau at vd = 0, where qacc is that extra term) J^T
// (qfrc_bias + M (R (omega_b x v_b), 0)).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "model/model.hpp"

namespace eomgen::description {

struct MujocoComparison {
  bool compared = false;
  std::string why_not;  // when not compared: what the model lacks for it
  int samples = 0;
  double M = 0, bias = 0, inverse = 0;  // the worst relative errors over the samples
  double threshold = 1e-9;
  bool passed() const { return !compared || (M <= threshold && bias <= threshold && inverse <= threshold); }
  /// The table `eomgen verify` prints beside the runtime's.
  std::string text() const;
};

/// The dynamics compared, in eomgen's coordinates (q with nq entries, v and vd with nv).
struct DynamicsFunctions {
  std::function<Eigen::MatrixXd(const Eigen::VectorXd& q)> mass_matrix;
  std::function<Eigen::VectorXd(const Eigen::VectorXd& q, const Eigen::VectorXd& v)> bias;  // c + g
  std::function<Eigen::VectorXd(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vd)> inverse_dynamics;
};

/// `model` as load() read it from an MJCF file (model.source), its runtime's dynamics (or
/// `functions`: a generated header's) against MuJoCo at `samples` random states. Not compared
/// (why_not set) when the model is not from MJCF, leaves joints of MuJoCo's model out (--tip)
/// or carries bodies MuJoCo's has not (--param payload).
MujocoComparison compare_with_mujoco(const model::Model& model, int samples, unsigned seed = 1);
MujocoComparison compare_with_mujoco(const model::Model& model, const DynamicsFunctions& functions, int samples,
                                     unsigned seed = 1);

}  // namespace eomgen::description
