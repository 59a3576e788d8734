// The Model: the one meeting point of eomgen. Parsers (YAML, URDF) produce it; the symbolic
// engine and, through to_runtime() (model/to_runtime.hpp), the numeric runtime consume it.
// Nothing downstream of it reads a description file.
//
// Every number is a GiNaC expression over the named parameters, so a description may keep masses
// and lengths symbolic; evaluate() folds them at their default values.
//
// The links form a tree (a serial chain is the tree whose joint i hangs from joint i - 1): joint
// i's `parent` is the joint whose link carries it (Featherstone's lambda(i), 0-based; -1 for the
// base), and the joints are in depth-first order, so a parent comes before its children and a
// subtree's joints are consecutive.
//
// Frames: joint i has a frame {j_i}, fixed in link i; `origin` is {j_i} in its parent's frame
// {j_parent} at q = 0 (the base {0} for a root joint), `screw` the joint's screw axis in {j_i}
// (unit: |omega| = 1, or omega = 0 and |v| = 1). The link's body (mass, centre of mass, inertia
// about the centre of mass) is stated in {j_i}. A joint offset is folded into `origin` by the
// parsers. Tip frames are fixed in links: the end effector of a chain, the feet of a quadruped.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "model/text.hpp"

namespace eomgen::model {

using GiNaC::ex;

/// Where something was written: file, 1-based line and column (0 when unknown).
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:column"; "file:line" when the column is unknown, "file" when the line is
};

/// A 3x1 or 3x3 matrix of expressions.
using Vec3 = GiNaC::matrix;
using Mat3 = GiNaC::matrix;
Vec3 vec3(const ex& x, const ex& y, const ex& z);
Mat3 identity3();
Mat3 zero3();

/// A rigid transform (R, p), as in the runtime: T x = R x + p.
struct Pose {
  Mat3 R = identity3();
  Vec3 p = vec3(0, 0, 0);
  Pose operator*(const Pose& o) const;
  Pose inverse() const;
};
/// A decimal angle within right_angle_tolerance of a multiple of pi/2, as exactly that multiple
/// (descriptions write pi/2 as 1.57079632679): its rotation then has exact zeros and ones, which
/// the symbolic engine folds away. Other angles are returned as they are.
constexpr double right_angle_tolerance = 1e-8;
ex snap_right_angle(const ex& angle);
/// R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's convention), exact for exact angles (and for decimal
/// right angles, see snap_right_angle).
Mat3 rotation_rpy(const ex& roll, const ex& pitch, const ex& yaw);
Mat3 rotation_about(int axis /* 0 = x, 1 = y, 2 = z */, const ex& angle);  // snaps right angles too

/// exp([S] theta) for a unit screw S (6x1, angular part first), exactly: a pure translation when
/// its angular part is zero.
Pose screw_motion(const GiNaC::matrix& S, const ex& theta);

/// A rigid body: mass, centre of mass and rotational inertia about the centre of mass.
struct Body {
  ex mass = 0;
  Vec3 com = vec3(0, 0, 0);
  Mat3 inertia = zero3();
};

enum class JointType { revolute, prismatic };

/// What the generator knows of a joint type, one row of joint_types each: a new type is a row
/// there, plus the mathematics where it differs (its screw, the readers' checks of it).
struct JointTypeTraits {
  JointType type;
  const char* name;            // "revolute": the YAML's and the URDF's word, and the one printed
  const char* urdf_unlimited;  // the URDF's word for it without position limits ("continuous"), or nullptr
  const char* unit;            // of the coordinate: "rad", "m"
  const char* rate_unit;       // of its velocity: "rad/s", "m/s"
  const char* effort_unit;     // of the joint's torque or force: "N m", "N"
  /// A rotation: the screw's angular part is the axis (|omega| = 1) and the coordinate an angle.
  /// Otherwise a translation: the screw is (0, v), |v| = 1, the axis v.
  bool rotation;
  bool trig;                   // the coordinate enters through sin and cos (the structured form's leaves s_k, c_k)
  int nq, nv;                  // its entries in q and in v: 1 and 1, as the generator indexes both by joint
  double free_range;           // half the range excite moves it in without a position limit: pi rad, 0.5 m
  double swing_start;          // where the report's free swing starts it without --q0 (within its limits)
};

/// Every joint type, in JointType's order.
inline constexpr JointTypeTraits joint_types[] = {
    // type, name, urdf_unlimited, unit, rate_unit, effort_unit, rotation, trig, nq, nv, free_range, swing_start
    {JointType::revolute, "revolute", "continuous", "rad", "rad/s", "N m", true, true, 1, 1, 3.141592653589793, 0.5},
    {JointType::prismatic, "prismatic", nullptr, "m", "m/s", "N", false, false, 1, 1, 0.5, 0.0},
};
constexpr const JointTypeTraits& traits(JointType type) { return joint_types[static_cast<std::size_t>(type)]; }
constexpr bool joint_types_in_order() {
  for (std::size_t k = 0; k < std::size(joint_types); ++k)
    if (static_cast<std::size_t>(joint_types[k].type) != k || joint_types[k].nq != 1 || joint_types[k].nv != 1) return false;
  return true;
}
static_assert(joint_types_in_order(), "joint_types: a row per JointType in its order, one coordinate each");

/// The joint type a description names ("revolute", "prismatic"), if any ("fixed" is none).
std::optional<JointType> joint_type_named(std::string_view name);
/// The joint type of a URDF joint type: its name, or its urdf_unlimited ("continuous" is
/// revolute); none for fixed, floating, planar and words URDF does not have.
std::optional<JointType> urdf_joint_type(std::string_view urdf_type);

struct Limits {
  std::optional<ex> lower, upper, velocity, effort;
};

/// A joint's row of a Denavit-Hartenberg table, as a description in the DH form gives it (the
/// report prints the table): a, alpha, d, theta, the joint's offset and the convention.
struct DhRow {
  ex a = 0, alpha = 0, d = 0, theta = 0;
  ex offset = 0;
  bool modified = false;  // Craig's modified convention; the standard one otherwise
};

/// A joint whose coordinate is tied to another's (URDF's <mimic>): q_i = multiplier q_source +
/// offset, so qd_i = multiplier qd_source and qdd_i = multiplier qdd_source. `source` is a joint
/// index of an independent joint (the readers resolve a mimic of a mimic to the joint at the end
/// of the chain, multiplying the multipliers). The joint keeps its frame, screw, body and
/// symbols; it adds no coordinate: nv counts the independent joints, and a generalized force on
/// the coupled joint is folded into its source's, multiplier times it (G^T tau, G the coupling
/// Jacobian d q_joints / d q).
struct Mimic {
  int source = -1;
  ex multiplier = 1;
  ex offset = 0;
  Location where;  // the <mimic> element, or the YAML key
};

struct Joint {
  Text name;
  JointType type = JointType::revolute;
  Location where;
  Pose origin;                      // {j_i} in {j_{i-1}} at q = 0
  GiNaC::matrix screw{6, 1};        // in {j_i}, angular part first
  GiNaC::symbol q, qd, qdd;         // coordinate, velocity, acceleration
  ex viscous = 0, coulomb = 0;      // friction: tau_f = viscous qd + coulomb sign(qd)
  ex armature = 0;                  // rotor inertia reflected to the joint
  Limits limits;
  std::optional<Mimic> mimic;       // set: the coordinate is tied to another joint's
  std::optional<DhRow> dh;          // set: the description gave the joint as a DH row
  int parent = -1;                  // lambda(i) - 1: the joint whose link carries this one, -1 the base
  Text link_name;
  Body link;                        // everything the joint moves up to the next joint (fixed links merged)
  /// False when the description gives no inertial for the link nor for anything fixed to it (a
  /// URDF link without <inertial>): the body is massless by omission, not by statement.
  bool inertial_given = true;
  /// Bodies added to the link after loading (a payload, `--param payload.*`), in {j_i}. Kept
  /// apart from `link` so that each stays polynomial in its parameters: their sum's centre of
  /// mass would be a ratio of them. Every consumer sums over bodies().
  std::vector<Body> attached;
  /// The link's bodies: `link`, then `attached`.
  std::vector<Body> bodies() const;
  /// The bodies a composite link is described as (the YAML's `bodies:`), each in {j_i} about its
  /// own centre of mass, before they are summed into `link`; empty otherwise. Only the printed
  /// derivation reads them (each body's own position, velocity and energy); every other consumer
  /// uses `link`. A reader or an edit that changes `link` afterwards clears them.
  struct Part {
    Text name;
    Body body;
  };
  std::vector<Part> parts;
};

/// A frame fixed in a link: `pose` is the frame in {j_link} (link -1: in the base {0}).
struct Frame {
  Text name;
  int link = -1;
  Pose pose;
};

struct Parameter {
  std::string name;                 // an identifier of every output (description/names.hpp)
  GiNaC::symbol symbol;
  double value = 0;                 // the default
  Text unit, description;
  Location where;
};

struct Model {
  std::string name;                 // an identifier of every output (description/names.hpp)
  Text description;
  Text source;                      // the file it was read from
  /// The format it was read in and by what: "URDF, read by urdfdom", "MJCF, compiled by MuJoCo 2.2.2".
  std::string format;
  std::vector<Parameter> parameters;  // in description order
  std::vector<Joint> joints;
  /// The tip frames, at least one. tips[0] is the tip {n+1} whose wrench the header's
  /// tip_wrench_torque takes: a chain's end effector, on its last link.
  std::vector<Frame> tips = {Frame{}};
  Vec3 gravity = vec3(0, 0, GiNaC::numeric(-981, 100));
  /// A floating base: the base {b} (where the root joints hang) is a free rigid body `base`
  /// (stated in {b}); q gains its position in {0} and unit quaternion (x, y, z, w), 7 entries
  /// first, and v its twist in {b}, (omega, v), 6 entries first. Fixed base otherwise: {b} = {0}.
  bool floating_base = false;
  Body base;
  /// The floating base's link as the description names it (a URDF's root link, a YAML's
  /// base.link.name); empty when it gives none. Tips name it `base` or by this name.
  Text base_name;
  /// What the reader accepted with a doubt, one line each: "file:line:column: warning: field: ...".
  std::vector<std::string> warnings;

  /// The joints, coupled ones included: joints.size(). Loops over joints run to it; entries of
  /// q and v are counted by coordinates().
  int dof() const { return static_cast<int>(joints.size()); }
  /// The independent joint coordinates: the joints that are not coupled (a mimic) to another.
  int coordinates() const;
  /// The sizes of v and q: coordinates() and coordinates() + 6, coordinates() + 7 with a
  /// floating base.
  int nv() const { return coordinates() + (floating_base ? 6 : 0); }
  int nq() const { return coordinates() + (floating_base ? 7 : 0); }
  /// Coupled joints: the joint space (one coordinate per joint) against the independent
  /// coordinates q (after a floating base's entries): joint i's coordinate is
  /// multiplier(i) q[coordinate(i)] + offset(i). An independent joint is coordinate k for the
  /// k-th independent joint, with multiplier 1 and offset 0; a coupled one has its source's.
  int coordinate(int joint) const;
  ex multiplier(int joint) const;
  ex offset(int joint) const;
  /// The joint whose own coordinate is independent coordinate k.
  int independent_joint(int k) const;
  /// True if some joint is coupled to another.
  bool coupled() const;
  /// G = d q_joints / d q, dof() x coordinates(): row i is multiplier(i) in column coordinate(i).
  /// A generalized force of the joints becomes G^T tau, their mass matrix G^T M G.
  GiNaC::matrix coupling() const;
  const Frame& tip() const { return tips.front(); }
  Frame& tip() { return tips.front(); }
  /// True if every joint hangs from the one before it.
  bool is_chain() const;
  /// True if the joints are in depth-first order: every parent is on the path from the base to
  /// the joint just before (a subtree's joints consecutive), and every tip on a link or the base.
  bool depth_first() const;
  /// The name of the link of joint i, "the base" for i = -1 (where a tip frame is fixed).
  Text link_name(int i) const;
  /// Joint i and the joints below it: i, i + 1, ... up to the end of its subtree (depth-first).
  std::vector<int> subtree(int i) const;
  /// The joints from the base to joint i, in order (i included).
  std::vector<int> path_to(int i) const;
  /// The tree of the velocities for a factorization of M without fill-in: parent[k] < k is the
  /// entry of v whose elimination row k of M = L^T D L reaches first (-1: none), so that L(k, j)
  /// is zero unless j is on k's path to the root (Featherstone's lambda for the LTDL
  /// factorization). Entries a and b of M are zero unless some body moves with both: a floating
  /// base's six move every body, a joint its subtree and a coupled joint's its source's. A chain
  /// gives k - 1; a coupled joint off its source's branch joins the branches (the fill-in of
  /// eliminating from the last entry up).
  std::vector<int> velocity_parents() const;
  /// True if some joint has viscous or Coulomb friction.
  bool has_friction() const;
  /// parameter symbol -> default value, for evaluate().
  GiNaC::exmap defaults() const;
  const Parameter* parameter(const std::string& parameter_name) const;
};

/// A symbol named `name` (a C identifier) whose LaTeX name is symbol_latex(name).
GiNaC::symbol make_symbol(const std::string& name);
/// A parameter's LaTeX name read from the structure of its identifier: the first letter (or a
/// Greek letter's name) is the symbol, the rest of the first word and its digits its subscript,
/// each further word after '_' one more subscript, digits after letters apart by a comma:
/// m1 -> m_{1}, L_1 -> L_{1}, lc1 -> l_{c1}, I_zz2 -> I_{zz,2}, theta2 -> \theta_{2},
/// m_cyl -> m_{\mathrm{cyl}} (a word of three letters or more upright), g -> g.
std::string symbol_latex(const std::string& name);
/// Why `tex` cannot be a symbol's LaTeX name in math mode (a description's `latex:` field), or
/// "" if it can: not empty, one line, braces balanced, none of $ % # & ~, no command that
/// reads or writes files or defines commands.
std::string latex_symbol_problem(const std::string& tex);
/// LaTeX for a coordinate's base name with a dot count: ("theta", "1", 1) -> \dot{\theta}_{1}.
std::string latex_name(const std::string& base, const std::string& index, int dots);
/// The coordinate, velocity and acceleration symbols for a coordinate name: q1 -> q1, qd1, qdd1;
/// theta1 -> theta1, thetad1, thetadd1.
void make_joint_symbols(Joint& joint, const std::string& coordinate);

/// A double as the shortest decimal that reads back to it (0.1 stays 0.1, not 0.1000000000000000055),
/// so that numbers imported from binary sources print as they were written.
GiNaC::numeric decimal(double x);
/// The shortest %g text that reads back to x ("0.1", "1e-05", "3", "150", "1e+06").
std::string shortest_decimal(double x);
/// a x + b as people write it, x a name: "x", "-x", "-0.5 x + 0.3", "2 x - 0.1" (a coupled joint's
/// tie in the outputs' comments).
std::string affine_text(double a, const std::string& x, double b);

/// The value of e with every parameter at its default (or at `values`), as a double. Throws
/// std::domain_error if e does not evaluate to a finite real number.
double evaluate(const ex& e, const GiNaC::exmap& values);

/// Numeric views used by validation and by `eomgen info`.
Eigen::Vector3d evaluate_vec3(const Vec3& v, const GiNaC::exmap& values);
Eigen::Matrix3d evaluate_mat3(const Mat3& m, const GiNaC::exmap& values);

/// The size of the terms the dynamics of `model` sum, at `values`: what a computed M, g or P
/// can be trusted to in double precision is a rounding error of these, not of the result (a
/// link 1e6 m from the axis of a joint that turns it about its own centre adds 1e12 to terms
/// whose sum is 0.1). The reach of a body from a joint is the length of the chain between them:
/// every joint's origin and axis offset on the way, `travel` for each prismatic joint between,
/// then the body's centre of mass.
struct DynamicsScale {
  /// Per entry j of v (a floating base's six first): sum over the bodies that entry moves of
  /// m reach^2 + |I_c| (Frobenius), plus the joint's armature: the size of M_jj's terms.
  std::vector<double> inertia;
  double inertia_from_base = 0;  // the same sum over every body, the reach from the base's origin
  double mass_reach = 0;         // sum of m reach from the base's origin: times |gravity|, g's and P's
  double mass = 0;               // every body's mass
  /// Per tip frame: its origin's reach from the base's origin, by way of every centre of mass of
  /// the links between (where the runtime's link frames are).
  std::vector<double> tip_reach;
};
DynamicsScale dynamics_scale(const Model& model, const GiNaC::exmap& values, double travel);

}  // namespace eomgen::model
