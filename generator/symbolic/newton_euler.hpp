// The pieces of the Newton-Euler schedule that the structured form and the regressor share: the
// variables' registration (a floating base's first), each joint frame on the DAG, and the forward
// pass of twists and accelerations (with gravity folded into the base's acceleration).
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <vector>

#include "model/model.hpp"
#include "symbolic/dag.hpp"

namespace eomgen::symbolic::detail {

GiNaC::ex dot(const GiNaC::matrix& a, const GiNaC::matrix& b);
GiNaC::matrix cross(const GiNaC::matrix& a, const GiNaC::matrix& b);

/// A joint frame {j_i} in its parent's frame, on the DAG.
struct Frame {
  GiNaC::matrix R, p;
};

/// The base {b} on the DAG: its twist and, for Newton-Euler, its acceleration without gravity
/// (all zero for a fixed base), and R_0b^T, which takes gravity into {b}.
struct BaseMotion {
  bool floating = false;
  GiNaC::matrix w, v, wd, vd;  // in {b}
  GiNaC::matrix Rt;            // R_0b^T
};

/// A link's twist (w, v) and acceleration (wd, vd) in its frame.
struct LinkMotion {
  GiNaC::matrix w, v, wd, vd;
};

/// Registers the variables with `dag` and appends them to q, qd, qdd: a floating base's pose
/// (constants to the DAG), twist and twist rate first, then each independent joint's (a coupled
/// joint has no variables of its own: its angle's sine and cosine are leaves over its source's,
/// Dag::add_coupled_angle). Returns the base's motion.
BaseMotion register_variables(const model::Model& model, Dag& dag, std::vector<GiNaC::symbol>& q,
                              std::vector<GiNaC::symbol>& qd, std::vector<GiNaC::symbol>& qdd);

/// Joint i's coordinate, velocity and acceleration over the DAG's variables: its own symbols, or
/// a coupled joint's multiplier q_source + offset, multiplier qd_source and multiplier qdd_source.
struct JointVariables {
  GiNaC::ex q, qd, qdd;
};
JointVariables joint_variables(const model::Model& model, int i);

/// {j_i} in {j_parent} at q_i: origin times the joint's screw motion, sines and cosines as leaves.
Frame joint_frame(Dag& dag, const model::Model& model, int i);

/// G^T x for x with a row per entry of joint space (a floating base's six, then one per joint):
/// each coupled joint's row added, times its multiplier, to its coordinate's (nv rows); x as it
/// is without coupled joints. Each entry a node.
GiNaC::matrix contract_rows(const model::Model& model, Dag& dag, const GiNaC::matrix& x);
/// x G, for x with a column per entry of joint space.
GiNaC::matrix contract_columns(const model::Model& model, Dag& dag, const GiNaC::matrix& x);

/// The forward pass, base to tips: V_i = Ad V_p + S_i qd_i, Vd_i = Ad Vd_p + ad_{V_i} S_i qd_i +
/// S_i qdd_i from Vd_b = (wd_b, vd_b - R_0b^T gravity); calls on_link(i, motion) for each joint in
/// order and returns the base's motion.
LinkMotion forward_motion(const model::Model& model, Dag& dag, const std::vector<Frame>& frames, const BaseMotion& base,
                          const GiNaC::matrix& gravity, const std::function<void(unsigned, const LinkMotion&)>& on_link);

/// A body's inertia about its frame's origin, in that frame: I_o, the first moment h = m c, the mass.
struct BodyInertia {
  GiNaC::matrix I_o = GiNaC::matrix(3, 3), h = GiNaC::matrix(3, 1);
  GiNaC::ex mass = 0;
};

/// tau (nv x 1, coupled joints contracted) by the structured form's Newton-Euler schedule, with
/// the links' inertias `links` (joint order) and a floating base's `base_body` as given (not
/// regrouped), the joints' armature the model's; without friction.
GiNaC::matrix newton_euler_tau(const model::Model& model, Dag& dag, const std::vector<Frame>& frames, const BaseMotion& base,
                               const std::vector<BodyInertia>& links, const BodyInertia& base_body, const GiNaC::matrix& gravity);

}  // namespace eomgen::symbolic::detail
