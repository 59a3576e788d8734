// Robots with coupled (mimic) joints for the tests, made from descriptions whose joints are
// independent by setting model::Joint::mimic, and what the tests compare them with: the same
// robot uncoupled, and G, the coupling Jacobian d(joint space)/d(coordinates).
#pragma once

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "description/load.hpp"
#include "model/model.hpp"

namespace eomgen::testing {

/// Joint `joint` of a model coupled to `source`: q_joint = multiplier q_source + offset.
struct Coupling {
  std::string joint, source;
  double multiplier = 1, offset = 0;
};

/// `m` with each coupling set on it (the joints found by name).
inline model::Model couple(model::Model m, const std::vector<Coupling>& couplings) {
  const auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < m.joints.size(); ++i)
      if (m.joints[i].name.raw() == name) return static_cast<int>(i);
    FAIL("no joint " << name << " in " << m.name);
    return -1;
  };
  for (const Coupling& c : couplings) {
    model::Mimic mimic;
    mimic.source = index(c.source);
    mimic.multiplier = model::decimal(c.multiplier);
    mimic.offset = model::decimal(c.offset);
    m.joints[static_cast<std::size_t>(index(c.joint))].mimic = mimic;
  }
  return m;
}

struct CoupledCase {
  std::string name;             // an identifier: the generated header's namespace
  model::Model coupled, independent;
};

/// The robots the coupled joints are proved on.
inline std::vector<CoupledCase> coupled_cases() {
  const std::string dir = std::string(EOMGEN_SOURCE_DIR) + "/robots/";
  const auto make = [&](const std::string& name, const std::string& file, const std::vector<Coupling>& couplings) {
    description::LoadOptions options;  // the file's own mimic joints independent: the couplings are the test's
    options.mimic = description::MimicPolicy::independent;
    const model::Model independent = description::load(dir + file, options);
    return CoupledCase{name, couple(independent, couplings), independent};
  };
  return {
      // A gripper: the second finger (prismatic, on a branch of its own) follows the first.
      make("panda_gripper", "urdf/panda_with_fingers.urdf", {{"panda_finger_joint2", "panda_finger_joint1", 1, 0}}),
      // A revolute joint at -0.5 times the one before it, 0.3 rad off.
      make("ur5_coupled_wrist", "ur5.yaml", {{"wrist_1_joint", "elbow_joint", -0.5, 0.3}}),
      // A prismatic joint at half another's travel, 0.1 m back.
      make("cartesian_coupled", "cartesian_ppp.yaml", {{"joint3", "joint1", 0.5, -0.1}}),
      // A floating base.
      make("ur5_floating_coupled", "ur5_floating.yaml", {{"elbow_joint", "shoulder_lift_joint", -0.5, 0.3}}),
      // Two joints of the right arm tied to one of the left, and a left joint tied to a later
      // right one (a chain of mimics as the readers leave it: resolved to its independent end).
      make("torso_coupled", "torso_two_arms.yaml",
           {{"right_shoulder_pitch", "left_shoulder_pitch", 1, 0},
            {"right_elbow", "left_shoulder_pitch", -0.5, 0.3},
            {"left_elbow", "right_shoulder_yaw", -1, 0}}),
  };
}

/// G, (joint space) x (nv): a floating base's six entries as they are, joint i's row its
/// multiplier in its coordinate's column.
inline Eigen::MatrixXd coupling_matrix(const model::Model& m) {
  const int ov = m.floating_base ? 6 : 0;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(ov + m.dof(), m.nv());
  for (int k = 0; k < ov; ++k) G(k, k) = 1;
  for (int i = 0; i < m.dof(); ++i) G(ov + i, ov + m.coordinate(i)) = model::evaluate(m.multiplier(i), m.defaults());
  return G;
}

/// A configuration of the independent coordinates (nq) in joint space: a floating base's seven
/// entries, then multiplier q + offset per joint.
inline Eigen::VectorXd joint_configuration(const model::Model& m, const Eigen::VectorXd& q) {
  const int oq = m.floating_base ? 7 : 0;
  Eigen::VectorXd q_j(oq + m.dof());
  q_j.head(oq) = q.head(oq);
  for (int i = 0; i < m.dof(); ++i)
    q_j[oq + i] = model::evaluate(m.multiplier(i), m.defaults()) * q[oq + m.coordinate(i)] + model::evaluate(m.offset(i), m.defaults());
  return q_j;
}

/// A random state of the independent coordinates: q (nq, a unit quaternion for a floating base),
/// qd and qdd (nv).
struct CoupledState {
  Eigen::VectorXd q, qd, qdd;
};
inline CoupledState random_coupled_state(const model::Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  CoupledState s{Eigen::VectorXd(m.nq()), Eigen::VectorXd(m.nv()), Eigen::VectorXd(m.nv())};
  for (int k = 0; k < m.nq(); ++k) s.q[k] = u(rng);
  if (m.floating_base) s.q.segment<4>(3).normalize();
  for (int k = 0; k < m.nv(); ++k) s.qd[k] = u(rng), s.qdd[k] = 2 * u(rng);
  return s;
}

}  // namespace eomgen::testing
