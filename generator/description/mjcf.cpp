#include "description/mjcf.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "description/checks.hpp"
#include "description/inertia.hpp"
#include "description/mujoco_compile.hpp"
#include "description/names.hpp"
#include "description/tree.hpp"
#include "error.hpp"

namespace eomgen::description {

namespace {

using model::ex;
using model::Location;

/// A rigid transform in doubles: x -> R x + p.
struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Transform operator*(const Transform& o) const { return {R * o.R, R * o.p + p}; }
};

Transform translation(const Eigen::Vector3d& p) { return {Eigen::Matrix3d::Identity(), p}; }

Eigen::Vector3d vector(const mjtNum* v) { return {v[0], v[1], v[2]}; }

/// MuJoCo's quaternion (w, x, y, z) as a rotation matrix.
Eigen::Matrix3d rotation(const mjtNum* quat) {
  return Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
}

/// The rounding a quaternion of right angles leaves (cos 90 deg = 2e-16, 1 - 1e-16) made the
/// exact 0 or 1 it is, so that the symbolic engine folds it away; any other number as it is.
double snapped(double x) {
  constexpr double tolerance = 1e-14;
  for (const double exact : {0.0, 1.0, -1.0})
    if (std::abs(x - exact) < tolerance) return exact;
  return x;
}

/// A pose in exact decimals: the rotation's entries snapped, the position's rounding to zero
/// (an anchor subtracted from itself through a rotation) made zero.
model::Pose pose_of(const Transform& T) {
  model::Pose pose;
  for (unsigned r = 0; r < 3; ++r) {
    const double p = T.p[static_cast<int>(r)];
    pose.p(r, 0) = model::decimal(snapped(p) == 0 ? 0.0 : p);
    for (unsigned c = 0; c < 3; ++c) pose.R(r, c) = model::decimal(snapped(T.R(static_cast<int>(r), static_cast<int>(c))));
  }
  return pose;
}


class Reader {
 public:
  Reader(const std::string& path, const LoadOptions& options)
      : path_(path), options_(options), compiled_(mujoco::compile(path)), m_(*compiled_.model),
        bodies_(mujoco::body_names(m_)), joints_(mujoco::joint_names(m_)) {}

  model::Model read();

 private:
  Location place(const char* kind, const std::string& name, const Location& fallback) const {
    const auto it = compiled_.places.find({kind, name});
    return it == compiled_.places.end() ? fallback : it->second;
  }
  Location body_place(int b) const { return place("body", bodies_[static_cast<std::size_t>(b)], compiled_.root); }
  Location joint_place(int j) const {
    return place("joint", joints_[static_cast<std::size_t>(j)], body_place(m_.jnt_bodyid[j]));
  }
  std::string body(int b) const { return bodies_[static_cast<std::size_t>(b)]; }
  std::string joint(int j) const { return joints_[static_cast<std::size_t>(j)]; }

  void check_names() const;
  void check_numbers() const;
  int floating_body() const;
  std::map<int, JointSpec::MimicSpec> couplings(std::vector<std::string>& unmodelled, Location& unmodelled_at) const;
  LinkSpec link_spec(int b, const Eigen::Vector3d& frame) const;
  model::Joint moving_joint(int j, double effort, bool effort_limited) const;

  std::string path_;
  LoadOptions options_;
  mujoco::Compiled compiled_;
  const mjModel& m_;
  std::vector<std::string> bodies_, joints_;
};

/// Names as the URDF reader checks them (description/names.hpp), every one in one run.
void Reader::check_names() const {
  Problems problems;
  for (int b = 0; b < m_.nbody; ++b)
    if (const auto problem = name_problem(body(b))) problems.add(body_place(b), "body.name", *problem);
  for (int j = 0; j < m_.njnt; ++j)
    if (const auto problem = name_problem(joint(j))) problems.add(joint_place(j), "joint.name", *problem);
  for (int s = 0; s < m_.nsite; ++s)
    if (const char* name = mj_id2name(&m_, mjOBJ_SITE, s))
      if (const auto problem = name_problem(name)) problems.add(place("site", name, compiled_.root), "site.name", *problem);
  problems.raise();
}

/// Every number read, finite and within max_magnitude (MuJoCo compiles 1e300 and what overflows
/// from it, a geom's inertia), all of them in one run.
void Reader::check_numbers() const {
  Problems problems;
  const auto check = [&](const mjtNum* x, int count, const Location& where, const std::string& field) {
    for (int k = 0; k < count; ++k)
      if (const auto problem = magnitude_problem(x[k])) {
        problems.add(where, field + (count > 1 ? "[" + std::to_string(k) + "]" : ""), *problem + " (as MuJoCo compiled it)");
        return;
      }
  };
  for (int b = 1; b < m_.nbody; ++b) {
    const std::string f = "body[" + body(b) + "].";
    check(m_.body_pos + 3 * b, 3, body_place(b), f + "pos");
    check(m_.body_quat + 4 * b, 4, body_place(b), f + "quat");
    check(m_.body_mass + b, 1, body_place(b), f + "inertial.mass");
    check(m_.body_ipos + 3 * b, 3, body_place(b), f + "inertial.pos");
    check(m_.body_iquat + 4 * b, 4, body_place(b), f + "inertial.quat");
    check(m_.body_inertia + 3 * b, 3, body_place(b), f + "inertial.diaginertia");
  }
  for (int j = 0; j < m_.njnt; ++j) {
    const std::string f = "joint[" + joint(j) + "].";
    check(m_.jnt_pos + 3 * j, 3, joint_place(j), f + "pos");
    check(m_.jnt_axis + 3 * j, 3, joint_place(j), f + "axis");
    check(m_.jnt_range + 2 * j, 2, joint_place(j), f + "range");
    if (m_.jnt_type[j] != mjJNT_HINGE && m_.jnt_type[j] != mjJNT_SLIDE) continue;
    const int dof = m_.jnt_dofadr[j];
    check(m_.qpos0 + m_.jnt_qposadr[j], 1, joint_place(j), f + "ref");
    check(m_.dof_armature + dof, 1, joint_place(j), f + "armature");
    check(m_.dof_damping + dof, 1, joint_place(j), f + "damping");
    check(m_.dof_frictionloss + dof, 1, joint_place(j), f + "frictionloss");
  }
  for (int s = 0; s < m_.nsite; ++s) {
    const char* name = mj_id2name(&m_, mjOBJ_SITE, s);
    const std::string f = "site[" + std::string(name ? name : std::to_string(s)) + "].";
    const Location where = name ? place("site", name, compiled_.root) : compiled_.root;
    check(m_.site_pos + 3 * s, 3, where, f + "pos");
    check(m_.site_quat + 4 * s, 4, where, f + "quat");
  }
  for (int a = 0; a < m_.nu; ++a) {
    check(m_.actuator_forcerange + 2 * a, 2, compiled_.root, "actuator[" + std::to_string(a) + "].forcerange");
    check(m_.actuator_gear + 6 * a, 1, compiled_.root, "actuator[" + std::to_string(a) + "].gear");
  }
  for (int e = 0; e < m_.neq; ++e) check(m_.eq_data + static_cast<std::ptrdiff_t>(e) * mjNEQDATA, 5, compiled_.root,
                                         "equality[" + std::to_string(e) + "].polycoef");
  check(m_.opt.gravity, 3, compiled_.root, "option.gravity");
  problems.raise();
}

/// The body of the world on a free joint, or -1: the floating base. One at most, alone in its
/// body, and the other bodies of the world without joints (scenery).
int Reader::floating_body() const {
  int found = -1;
  for (int j = 0; j < m_.njnt; ++j) {
    const int b = m_.jnt_bodyid[j];
    if (m_.jnt_type[j] != mjJNT_FREE || m_.body_parentid[b] != 0) continue;
    if (found >= 0)
      throw DescriptionError(joint_place(j), "joint[" + joint(j) + "]",
                             "expected one body on a free joint (the floating base), found a second: body '" + body(b) +
                                 "' besides '" + body(found) + "'; eomgen models one tree");
    if (m_.body_jntnum[b] != 1)
      throw DescriptionError(joint_place(j), "joint[" + joint(j) + "]",
                             "expected the free joint alone in body '" + body(b) + "', found " +
                                 std::to_string(m_.body_jntnum[b] - 1) + " more joints in it; put them in a child body");
    found = b;
  }
  if (found < 0) return found;
  for (int b = 1; b < m_.nbody; ++b) {
    if (m_.body_rootid[b] == found || m_.body_jntnum[b] == 0) continue;
    const int top = m_.body_rootid[b];
    throw DescriptionError(body_place(top), "body[" + body(top) + "]",
                           "expected the floating base '" + body(found) +
                               "' to be the only body of the world that moves, found body '" + body(top) +
                               "' with joints too (joint '" + joint(m_.body_jntadr[b]) + "'); eomgen models one tree");
  }
  return found;
}

/// Joint equality constraints that are linear: the first joint coupled to the second, as URDF's
/// mimic. MuJoCo's constraint is y - y0 = a0 + a1 (x - x0), y0 and x0 the joints' qpos0.
std::map<int, JointSpec::MimicSpec> Reader::couplings(std::vector<std::string>& unmodelled, Location& unmodelled_at) const {
  std::map<int, JointSpec::MimicSpec> out;
  for (int e = 0; e < m_.neq; ++e) {
    const char* written = mj_id2name(&m_, mjOBJ_EQUALITY, e);
    const std::string name = written ? written : "";
    const mjtNum* a = m_.eq_data + static_cast<std::ptrdiff_t>(e) * mjNEQDATA;
    const Location where = place("equality", name, compiled_.root);
    const int y = m_.eq_obj1id[e], x = m_.eq_obj2id[e];
    std::string why;
    if (m_.eq_type[e] != mjEQ_JOINT) why = "not a joint coupling";
    else if (x < 0) why = "joint '" + joint(y) + "' held at a constant";
    else if (a[2] != 0 || a[3] != 0 || a[4] != 0) why = "not linear: polycoef has terms of degree 2 and more";
    else if (!m_.eq_active[e]) why = "inactive";
    else if (a[1] == 0) why = "a multiplier of 0";
    if (!why.empty()) {
      unmodelled.push_back("equality" + (name.empty() ? "" : " " + name) + " (" + why + ")");
      if (unmodelled_at.file.empty()) unmodelled_at = where;
      continue;
    }
    const double y0 = m_.qpos0[m_.jnt_qposadr[y]], x0 = m_.qpos0[m_.jnt_qposadr[x]];
    JointSpec::MimicSpec spec;
    spec.joint = joint(x);
    spec.multiplier = model::decimal(a[1]);
    spec.offset = model::decimal(y0 + a[0] - a[1] * x0);
    spec.where = where;
    out[y] = spec;
  }
  return out;
}

/// Body b as a link whose frame is at `frame` in the body's frame (a joint's anchor).
LinkSpec Reader::link_spec(int b, const Eigen::Vector3d& frame) const {
  LinkSpec spec;
  spec.name = body(b);
  spec.where = body_place(b);
  spec.field = "body[" + body(b) + "].inertial";
  NumericBody n;
  n.mass = m_.body_mass[b];
  n.com = vector(m_.body_ipos + 3 * b) - frame;
  const Eigen::Matrix3d R = rotation(m_.body_iquat + 4 * b);
  const Eigen::Vector3d I = vector(m_.body_inertia + 3 * b);
  n.inertia = R * I.asDiagonal() * R.transpose();
  for (Eigen::Index k = 0; k < 9; ++k)
    if (std::abs(n.inertia.data()[k]) < 1e-15 * I.maxCoeff()) n.inertia.data()[k] = 0;  // the rotation's rounding
  n.inertia = (0.5 * (n.inertia + n.inertia.transpose())).eval();
  spec.written = "mass " + model::shortest_decimal(n.mass) + " kg, principal moments " + model::shortest_decimal(I[0]) + " " +
                 model::shortest_decimal(I[1]) + " " + model::shortest_decimal(I[2]) + " (as MuJoCo compiled them)";
  spec.body = to_body(n);
  spec.shape_only = n.mass == 0 && m_.body_geomnum[b] > 0;
  return spec;
}

model::Joint Reader::moving_joint(int j, double effort, bool effort_limited) const {
  model::Joint out;
  out.name = joint(j);
  out.where = joint_place(j);
  const bool hinge = m_.jnt_type[j] == mjJNT_HINGE;
  out.type = hinge ? model::JointType::revolute : model::JointType::prismatic;
  const Eigen::Vector3d u = vector(m_.jnt_axis + 3 * j).normalized();
  out.screw = GiNaC::matrix(6, 1);
  for (unsigned k = 0; k < 3; ++k) out.screw(hinge ? k : k + 3, 0) = model::decimal(snapped(u[static_cast<int>(k)]));
  const int dof = m_.jnt_dofadr[j];
  out.viscous = model::decimal(m_.dof_damping[dof]);
  out.coulomb = model::decimal(m_.dof_frictionloss[dof]);
  out.armature = model::decimal(m_.dof_armature[dof]);
  if (m_.jnt_limited[j]) {
    out.limits.lower = model::decimal(m_.jnt_range[2 * j]);
    out.limits.upper = model::decimal(m_.jnt_range[2 * j + 1]);
  }
  if (effort_limited) out.limits.effort = model::decimal(effort);
  return out;
}

model::Model Reader::read() {
  check_names();
  check_numbers();
  const int base = floating_body();
  if (options_.floating_base && base < 0)
    throw DescriptionError(compiled_.root, "--floating-base",
                           "an MJCF model states its floating base itself, with a free joint (<freejoint/>) in a body "
                           "of the world; this one has none");
  LoadOptions tree_options = options_;
  tree_options.floating_base = base >= 0;
  TreeBuilder tree(compiled_.root, tree_options, Summation::floating);
  for (const std::string& w : compiled_.warnings) tree.warn(w);

  std::vector<std::string> unmodelled = compiled_.unmodelled;
  Location unmodelled_at = compiled_.unmodelled_at;
  const std::map<int, JointSpec::MimicSpec> mimic = couplings(unmodelled, unmodelled_at);
  if (!unmodelled.empty())
    tree.warn(warning_line(unmodelled_at, "",
                           "not modelled (eomgen's equations have no tendons and no constraints but linear joint "
                           "couplings): " + listed(unmodelled)));

  // Effort limits: the force range of each force-limited actuator on a joint, times its gear.
  std::vector<double> effort(static_cast<std::size_t>(m_.njnt), 0.0);
  std::vector<bool> limited(static_cast<std::size_t>(m_.njnt), false);
  for (int a = 0; a < m_.nu; ++a) {
    if (m_.actuator_trntype[a] != mjTRN_JOINT || !m_.actuator_forcelimited[a]) continue;
    const auto j = static_cast<std::size_t>(m_.actuator_trnid[2 * a]);
    const double range = std::max(std::abs(m_.actuator_forcerange[2 * a]), std::abs(m_.actuator_forcerange[2 * a + 1]));
    effort[j] += range * std::abs(m_.actuator_gear[6 * a]);
    limited[j] = true;
  }

  // The bodies in MuJoCo's order (depth-first, children in the order of the file): each body's
  // link frame is at the anchor of its last joint, `frame[b]` in the body's own frame.
  const int root = base >= 0 ? base : 0;
  const auto modelled = [&](int b) { return root == 0 || m_.body_rootid[b] == root; };
  std::vector<Eigen::Vector3d> frame(static_cast<std::size_t>(m_.nbody), Eigen::Vector3d::Zero());
  if (root == 0) {
    LinkSpec world;
    world.name = body(0);
    world.where = compiled_.root;
    world.field = "worldbody";
    tree.add_root(world);
  } else {
    tree.add_root(link_spec(root, Eigen::Vector3d::Zero()));
  }
  for (int b = 1; b < m_.nbody; ++b) {
    if (b == root || !modelled(b)) continue;
    const int p = m_.body_parentid[b];
    const Transform placed = translation(-frame[static_cast<std::size_t>(p)]) *
                             Transform{rotation(m_.body_quat + 4 * b), vector(m_.body_pos + 3 * b)};
    std::string parent_link = body(p);
    if (m_.body_jntnum[b] == 0) {
      JointSpec fixed;
      fixed.name = body(b);
      fixed.where = body_place(b);
      fixed.parent_link = parent_link;
      fixed.child_link = body(b);
      fixed.origin = pose_of(placed);
      tree.add_link(link_spec(b, Eigen::Vector3d::Zero()));
      tree.add_joint(std::move(fixed));
      continue;
    }
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // the last joint's, in the body's frame
    for (int k = 0; k < m_.body_jntnum[b]; ++k) {
      const int j = m_.body_jntadr[b] + k;
      const bool last = k + 1 == m_.body_jntnum[b];
      const int type = m_.jnt_type[j];
      const Eigen::Vector3d at = type == mjJNT_HINGE ? vector(m_.jnt_pos + 3 * j) : anchor;
      Transform origin = (k == 0 ? placed : Transform{}) * translation(at - anchor);
      JointSpec spec;
      spec.name = joint(j);
      spec.where = joint_place(j);
      spec.parent_link = parent_link;
      spec.child_link = last ? body(b) : body(b) + "/" + joint(j);
      if (type == mjJNT_HINGE || type == mjJNT_SLIDE) {
        // MuJoCo moves the body by qpos - qpos0 (qpos0 the joint's ref): the ref in the frame.
        const double ref = m_.qpos0[m_.jnt_qposadr[j]];
        const Eigen::Vector3d u = vector(m_.jnt_axis + 3 * j).normalized();
        if (ref != 0)
          origin = origin * (type == mjJNT_HINGE ? Transform{Eigen::AngleAxisd(-ref, u).toRotationMatrix(), Eigen::Vector3d::Zero()}
                                                 : translation(-ref * u));
        spec.moving = moving_joint(j, effort[static_cast<std::size_t>(j)], limited[static_cast<std::size_t>(j)]);
        if (const auto c = mimic.find(j); c != mimic.end()) spec.mimic = c->second;
      } else if (type == mjJNT_BALL) {
        spec.unsupported = "expected a hinge or slide joint, found a ball joint (three rotations about one point), "
                           "which eomgen does not model; write it as three hinge joints in the body, or model less (--tip)";
      } else {
        spec.unsupported = "expected a hinge or slide joint, found a free joint below the top of the tree (a free "
                           "joint in a body of the world is the floating base)";
      }
      spec.origin = pose_of(origin);
      if (last) {
        tree.add_link(link_spec(b, at));
      } else {
        LinkSpec between;  // massless: MuJoCo's joints of one body act one after the other
        between.name = spec.child_link;
        between.where = spec.where;
        between.field = "body[" + body(b) + "]";
        between.body = model::Body{};
        tree.add_link(between);
      }
      parent_link = spec.child_link;
      anchor = at;
      tree.add_joint(std::move(spec));
    }
    frame[static_cast<std::size_t>(b)] = anchor;
  }
  for (int s = 0; s < m_.nsite; ++s) {
    const int b = m_.site_bodyid[s];
    const char* name = mj_id2name(&m_, mjOBJ_SITE, s);
    if (name == nullptr || !*name || (b != root && !modelled(b)) || (b == 0 && root != 0)) continue;
    FrameSpec site;
    site.name = name;
    site.link = body(b);
    site.pose = pose_of(translation(-frame[static_cast<std::size_t>(b)]) *
                        Transform{rotation(m_.site_quat + 4 * s), vector(m_.site_pos + 3 * s)});
    site.where = place("site", name, body_place(b));
    tree.add_frame(std::move(site));
  }

  model::Model out;
  const std::string model_name = m_.names ? m_.names : "";
  out.name = identifier_from(model_name, "robot", IdentifierUse::robot);
  if (out.name != model_name) {
    const auto problem = identifier_problem(model_name, IdentifierUse::robot);
    tree.warn(warning_line(compiled_.root, "mujoco.model",
                           "the model's name " + quote(model_name) + ": " + problem.value_or("") +
                               " (it names the generated namespace, C prefix and MATLAB class); using " + quote(out.name) +
                               " (generate --name chooses another)"));
  }
  out.source = path_;
  out.format = "MJCF, compiled by " + mujoco::version();
  out.gravity = model::vec3(model::decimal(m_.opt.gravity[0]), model::decimal(m_.opt.gravity[1]),
                            model::decimal(m_.opt.gravity[2]));
  out = tree.finish(std::move(out));

  std::set<std::string> in_model;
  for (const model::Joint& j : out.joints) in_model.insert(j.name.raw());
  std::vector<std::string> skipped, ends;
  for (int j = 0; j < m_.njnt; ++j)
    if ((m_.jnt_type[j] == mjJNT_HINGE || m_.jnt_type[j] == mjJNT_SLIDE) && !in_model.count(joint(j))) skipped.push_back(joint(j));
  for (const model::Frame& tip : out.tips) ends.push_back(tip.name.raw());
  const bool chain = out.is_chain() && out.tips.size() == 1;
  out.description = "Imported from the MJCF model " + model_name + ": the " + (chain ? "chain" : "tree") + " from body " +
                    body(root) + (ends.size() == 1 ? " to " : " to the frames ") + listed(ends) +
                    (out.floating_base ? ", on body " + body(root) + " as a floating base (its free joint)" : "") + ".";
  if (!skipped.empty())
    out.description = out.description.raw() + " Not modelled (off the " + (chain ? "chain" : "tree") + "): " + listed(skipped) + ".";
  return out;
}

}  // namespace

model::Model load_mjcf(const std::string& path, const LoadOptions& options) { return Reader(path, options).read(); }

}  // namespace eomgen::description
