#include "symbolic/structured.hpp"

#include "symbolic/newton_euler.hpp"

#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "error.hpp"

namespace eomgen::symbolic {

using GiNaC::ex;
using GiNaC::matrix;

namespace detail {

ex dot(const matrix& a, const matrix& b) {
  ex s = 0;
  for (unsigned k = 0; k < 3; ++k) s += a(k, 0) * b(k, 0);
  return s;
}

matrix cross(const matrix& a, const matrix& b) {
  return model::vec3(a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0), a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0),
                     a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0));
}

namespace {

/// R(quat) for a unit quaternion (x, y, z, w): the base's orientation R_0b.
matrix rotation_of(const std::vector<GiNaC::symbol>& pose) {
  const ex x = pose[3], y = pose[4], z = pose[5], w = pose[6];
  return matrix(3, 3, GiNaC::lst{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
                                 2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),  //
                                 2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)});
}

}  // namespace

BaseMotion register_variables(const model::Model& model, Dag& dag, std::vector<GiNaC::symbol>& q,
                              std::vector<GiNaC::symbol>& qd, std::vector<GiNaC::symbol>& qdd) {
  const bool floating = model.floating_base;
  // The DAG's own symbols named apart from the description's.
  std::set<std::string> taken;
  for (const model::Parameter& p : model.parameters) taken.insert(p.name);
  for (const model::Joint& j : model.joints)
    for (const GiNaC::symbol* s : {&j.q, &j.qd, &j.qdd}) taken.insert(s->get_name());
  dag.avoid_names(taken);
  BaseMotion base{floating, model::vec3(0, 0, 0), model::vec3(0, 0, 0), model::vec3(0, 0, 0), model::vec3(0, 0, 0),
                  model::identity3()};
  if (floating) {
    // The base's configuration (position in {0}, unit quaternion) is a constant to the DAG, as
    // nothing is differentiated by it; its twist and acceleration are variables, each the slot
    // of a joint without sines.
    const char* pose_names[] = {"base_x", "base_y", "base_z", "base_qx", "base_qy", "base_qz", "base_qw"};
    const char* pose_latex[] = {"x_{b}", "y_{b}", "z_{b}", "\\epsilon_{x}", "\\epsilon_{y}", "\\epsilon_{z}", "\\eta"};
    for (int k = 0; k < 7; ++k) q.emplace_back(pose_names[k], pose_latex[k]);
    const char* twist[] = {"wx", "wy", "wz", "vx", "vy", "vz"};
    const char* twist_latex[] = {"\\omega_{x}", "\\omega_{y}", "\\omega_{z}", "v_{x}", "v_{y}", "v_{z}"};
    matrix V(6, 1), A(6, 1);
    for (int k = 0; k < 6; ++k) {
      const GiNaC::symbol rate(std::string("base_") + twist[k], std::string(twist_latex[k]) + "^{b}");
      const GiNaC::symbol rate_d(std::string("base_") + twist[k] + "d", std::string("\\dot{") + twist_latex[k] + "}^{b}");
      qd.push_back(rate);
      qdd.push_back(rate_d);
      dag.add_joint(GiNaC::symbol(std::string("base_slot_") + twist[k]), rate, rate_d, false, std::string("b") + twist[k]);
      V(static_cast<unsigned>(k), 0) = rate, A(static_cast<unsigned>(k), 0) = rate_d;
    }
    base.w = model::vec3(V(0, 0), V(1, 0), V(2, 0)), base.v = model::vec3(V(3, 0), V(4, 0), V(5, 0));
    base.wd = model::vec3(A(0, 0), A(1, 0), A(2, 0)), base.vd = model::vec3(A(3, 0), A(4, 0), A(5, 0));
    base.Rt = dag.node(rotation_of(q).transpose());
  }
  for (int i = 0; i < model.dof(); ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    if (j.mimic) continue;
    q.push_back(j.q);
    qd.push_back(j.qd);
    qdd.push_back(j.qdd);
    dag.add_joint(j.q, j.qd, j.qdd, model::traits(j.type).trig, std::to_string(i + 1));
  }
  // The coupled joints' angles, once their sources are registered (a source may come after).
  for (int i = 0; i < model.dof(); ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    if (j.mimic && model::traits(j.type).trig)
      dag.add_coupled_angle(j.q, (floating ? 6 : 0) + model.coordinate(i), model.multiplier(i), model.offset(i),
                            std::to_string(i + 1));
  }
  return base;
}

JointVariables joint_variables(const model::Model& model, int i) {
  const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
  if (!j.mimic) return {j.q, j.qd, j.qdd};
  const model::Joint& source = model.joints[static_cast<std::size_t>(model.independent_joint(model.coordinate(i)))];
  const ex a = model.multiplier(i);
  return {a * source.q + model.offset(i), a * source.qd, a * source.qdd};
}

Frame joint_frame(Dag& dag, const model::Model& model, int i) {
  const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
  const model::Pose T = j.origin * model::screw_motion(j.screw, j.q);  // {j_i} in {j_parent}
  // A coupled joint's sines and cosines are its coupled angle's leaves; what is left of its own
  // coordinate (a prismatic joint's travel) is its source's, through the coupling.
  GiNaC::exmap coupled;
  if (j.mimic) coupled[j.q] = joint_variables(model, i).q;
  const auto leaves = [&](const ex& e) {
    const ex l = dag.to_leaves(e.expand());
    return coupled.empty() ? l : l.subs(coupled).expand();
  };
  Frame frame{matrix(3, 3), matrix(3, 1)};
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned k = 0; k < 3; ++k) frame.R(r, k) = dag.node(leaves(T.R(r, k)));
    frame.p(r, 0) = dag.node(leaves(T.p(r, 0)));
  }
  return frame;
}

matrix contract_rows(const model::Model& model, Dag& dag, const matrix& x) {
  if (!model.coupled()) return x;
  const unsigned ov = model.floating_base ? 6 : 0;
  matrix out(static_cast<unsigned>(model.nv()), x.cols());
  for (unsigned c = 0; c < x.cols(); ++c) {
    for (unsigned k = 0; k < ov; ++k) out(k, c) = x(k, c);
    for (int i = 0; i < model.dof(); ++i) {
      const unsigned r = ov + static_cast<unsigned>(model.coordinate(i));
      out(r, c) = out(r, c) + model.multiplier(i) * x(ov + static_cast<unsigned>(i), c);
    }
  }
  return dag.node(out);
}

matrix contract_columns(const model::Model& model, Dag& dag, const matrix& x) {
  return contract_rows(model, dag, x.transpose()).transpose();
}

LinkMotion forward_motion(const model::Model& model, Dag& dag, const std::vector<Frame>& frames, const BaseMotion& base,
                          const matrix& gravity, const std::function<void(unsigned, const LinkMotion&)>& on_link) {
  const auto n = static_cast<unsigned>(model.dof());
  const LinkMotion B{base.w, base.v, base.wd, dag.node(base.vd.sub(base.Rt.mul(gravity)))};
  std::vector<LinkMotion> V(n);
  for (unsigned i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[i];
    const JointVariables x = joint_variables(model, static_cast<int>(i));
    const LinkMotion& up = j.parent >= 0 ? V[static_cast<unsigned>(j.parent)] : B;
    const matrix Rt = frames[i].R.transpose();
    const matrix& p = frames[i].p;
    const matrix sw = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
    const matrix sv = model::vec3(j.screw(3, 0), j.screw(4, 0), j.screw(5, 0));
    // Ad_{T_{i,p}} (w, v) = (R^T w, R^T (v + w x p)).
    const matrix w_in = dag.node(Rt.mul(up.w));
    const matrix v_in = dag.node(Rt.mul(up.v.add(cross(up.w, p))));
    const matrix wd_in = dag.node(Rt.mul(up.wd));
    const matrix vd_in = dag.node(Rt.mul(up.vd.add(cross(up.wd, p))));
    LinkMotion& m = V[i];
    m.w = dag.node(w_in.add(sw.mul_scalar(x.qd)));
    m.v = dag.node(v_in.add(sv.mul_scalar(x.qd)));
    // ad_{V_i} S qd = (w x sw, w x sv + v x sw) qd.
    m.wd = dag.node(wd_in.add(cross(m.w, sw).mul_scalar(x.qd)).add(sw.mul_scalar(x.qdd)));
    m.vd = dag.node(vd_in.add(cross(m.w, sv).add(cross(m.v, sw)).mul_scalar(x.qd)).add(sv.mul_scalar(x.qdd)));
    on_link(i, m);
  }
  return B;
}

}  // namespace detail

namespace {

using detail::BaseMotion;
using detail::cross;
using detail::dot;
using detail::Frame;

/// G about the frame origin: I_o = I_c + m (|c|^2 1 - c c^T), h = m c.
struct Inertia {
  matrix I_o, h;
  ex mass;
};

/// Of bodies fixed in one frame, their sum (a link and its payload), as expressions.
Inertia inertia_sum(const std::vector<model::Body>& bodies) {
  Inertia G{matrix(3, 3), matrix(3, 1), 0};
  for (const model::Body& body : bodies) {
    const matrix& c = body.com;
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < 3; ++k)
        G.I_o(r, k) += body.inertia(r, k) + body.mass * ((r == k ? dot(c, c) : ex(0)) - c(r, 0) * c(k, 0));
    G.h = G.h.add(c.mul_scalar(body.mass));
    G.mass += body.mass;
  }
  return G;
}

/// The same with I_o and h as nodes.
Inertia inertia_about_origin(Dag& dag, const std::vector<model::Body>& bodies) {
  Inertia G = inertia_sum(bodies);
  G.I_o = dag.node(G.I_o);
  G.h = dag.node(G.h);
  return G;
}

Inertia carried(Dag& dag, const Inertia& G, const Frame& frame);

/// Zero if `e` is a number equal to zero (a float difference such as 0.5 - 0.5), else `e`.
ex exact_zero(const ex& e) { return GiNaC::is_a<GiNaC::numeric>(e) && e.is_zero() ? ex(0) : e; }

/// The links' inertias about their frame origins for Newton-Euler, with the grouping of inertial
/// parameters (Khalil and Dombre's regrouping, applied to the values). The part of a revolute
/// joint's link that turning about the joint's axis a (through {j_i}'s origin) leaves unchanged
/// and that has no inertia about a -- all its mass, its first moment along a, and alpha (1 - a a^T)
/// of its inertia -- moves the same with the parent's link, so it is carried into the parent (into
/// a floating base; a fixed base takes it). tau is unchanged; the link keeps fewer nonzero
/// parameters (no mass, no first moment along a and, for a coordinate axis a = e_k, one diagonal
/// entry zero: I_yy for a = e_z), which removes their products from the schedule. A prismatic
/// joint's link gives its parent its whole moment of inertia. Tips first, so that each link passes
/// on what it received.
struct GroupedInertias {
  std::vector<Inertia> links;
  Inertia base;  // a floating base's, with what its root links gave it
};
GroupedInertias grouped_inertias(const model::Model& model, Dag& dag) {
  const auto n = static_cast<unsigned>(model.dof());
  std::vector<Inertia> G;
  for (unsigned i = 0; i < n; ++i) G.push_back(inertia_sum(model.joints[i].bodies()));
  Inertia base = model.floating_base ? inertia_sum({model.base}) : Inertia{matrix(3, 3), matrix(3, 1), 0};
  const auto add_into = [](Inertia& into, const Inertia& part) {
    into.I_o = into.I_o.add(part.I_o);
    into.h = into.h.add(part.h);
    into.mass += part.mass;
  };
  const auto give = [&](const model::Joint& j, const Inertia& piece) {
    if (j.parent >= 0 || model.floating_base)
      add_into(j.parent >= 0 ? G[static_cast<unsigned>(j.parent)] : base, carried(dag, piece, Frame{j.origin.R, j.origin.p}));
  };
  for (unsigned i = n; i-- > 0;) {
    const model::Joint& j = model.joints[i];
    if (!model::traits(j.type).rotation) {
      // A translation: the link turns with its parent, so its inertia about the origin without its
      // mass and first moment (a pure moment of inertia, the same about every point) is the
      // parent's to carry.
      give(j, Inertia{G[i].I_o, matrix(3, 1), 0});
      G[i].I_o = matrix(3, 3);
      continue;
    }
    if (!j.screw(3, 0).is_zero() || !j.screw(4, 0).is_zero() || !j.screw(5, 0).is_zero()) continue;
    const matrix a = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
    // alpha: for a = +-e_k, the diagonal entry before k's (cyclically; I_yy for e_z) goes to zero.
    ex alpha = 0;
    for (unsigned k = 0; k < 3; ++k)
      if (a((k + 1) % 3, 0).is_zero() && a((k + 2) % 3, 0).is_zero()) alpha = G[i].I_o((k + 2) % 3, (k + 2) % 3);
    Inertia piece{matrix(3, 3), a.mul_scalar(dot(G[i].h, a)), G[i].mass};
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < 3; ++k) piece.I_o(r, k) = alpha * ((r == k ? ex(1) : ex(0)) - a(r, 0) * a(k, 0));
    Inertia& own = G[i];
    for (unsigned r = 0; r < 3; ++r) {
      for (unsigned k = 0; k < 3; ++k) own.I_o(r, k) = exact_zero((own.I_o(r, k) - piece.I_o(r, k)).expand());
      own.h(r, 0) = exact_zero((own.h(r, 0) - piece.h(r, 0)).expand());
    }
    own.mass = 0;
    give(j, piece);
  }
  const auto as_nodes = [&](const Inertia& g) { return Inertia{dag.node(g.I_o), dag.node(g.h), dag.node(g.mass)}; };
  std::vector<Inertia> nodes;
  for (const Inertia& g : G) nodes.push_back(as_nodes(g));
  return {nodes, as_nodes(base)};
}

/// U = [wd]x + [w]x [w]x, so that wd x p + w x (w x p) = U p (Khalil and Kleinfinger's): the
/// products w_i w_k are made once for the body's first moment and every child's offset. Against
/// wd x p + w x (w x p) written out, inverse_dynamics took 288 mul instead of 300 on the RX-90 with
/// a Prepared, 283 instead of 292 on the PUMA 560, 697 instead of 753 on Solo-12.
matrix motion_matrix(Dag& dag, const matrix& w, const matrix& wd) {
  const auto ww = [&](unsigned i, unsigned k) { return dag.node(w(i, 0) * w(k, 0)); };
  matrix U(3, 3);
  U(0, 0) = -(ww(1, 1) + ww(2, 2));
  U(1, 1) = -(ww(0, 0) + ww(2, 2));
  U(2, 2) = -(ww(0, 0) + ww(1, 1));
  U(0, 1) = ww(0, 1) - wd(2, 0), U(1, 0) = ww(0, 1) + wd(2, 0);
  U(0, 2) = ww(0, 2) + wd(1, 0), U(2, 0) = ww(0, 2) - wd(1, 0);
  U(1, 2) = ww(1, 2) - wd(0, 0), U(2, 1) = ww(1, 2) + wd(0, 0);
  return dag.node(U);
}

/// G Vd - ad_V^T G V as (moment, force), written with the origin's classical acceleration
/// a = vd + w x v (Khalil's form; the Jacobi identity turns w x (h x v) - v x (h x w) into
/// h x (w x v)): (I_o wd + w x I_o w + h x a, m a + U h). Fewer products than G Vd - ad_V^T (G V)
/// spelled out, and no v.
std::pair<matrix, matrix> body_wrench(Dag& dag, const Inertia& G, const matrix& w, const matrix& wd, const matrix& a) {
  const matrix Iw = dag.node(G.I_o.mul(w));
  matrix m = dag.node(G.I_o.mul(wd).add(cross(w, Iw)).add(cross(G.h, a)));
  matrix f = dag.node(a.mul_scalar(G.mass).add(motion_matrix(dag, w, wd).mul(G.h)));
  return {m, f};
}

/// The classical acceleration a_i = vd_i + w_i x v_i of {j_i}'s origin, from the parent's
/// (w_p, wd_p, a_p) without the origin's velocity where the joint allows it: across {j_i}'s
/// offset p and rotation R, a = R^T (a_p + U_p p) (motion_matrix: wd_p x p + w_p x (w_p x p)); a revolute joint whose
/// axis passes through the origin adds nothing to it, a prismatic one 2 w x s qd + s qdd.
matrix classical_acceleration(Dag& dag, const model::Joint& j, const detail::JointVariables& x, const Frame& frame,
                              const matrix& w_p, const matrix& wd_p, const matrix& a_p, const detail::LinkMotion& V) {
  const matrix sw = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
  const matrix sv = model::vec3(j.screw(3, 0), j.screw(4, 0), j.screw(5, 0));
  const bool through_origin = sv(0, 0).is_zero() && sv(1, 0).is_zero() && sv(2, 0).is_zero();
  const bool sliding = sw(0, 0).is_zero() && sw(1, 0).is_zero() && sw(2, 0).is_zero();
  if (!through_origin && !sliding) return dag.node(V.vd.add(cross(V.w, V.v)));
  const matrix& p = frame.p;
  matrix a = dag.node(frame.R.transpose().mul(a_p.add(motion_matrix(dag, w_p, wd_p).mul(p))));
  if (!through_origin) a = dag.node(a.add(cross(V.w, sv).mul_scalar(2 * x.qd)).add(sv.mul_scalar(x.qdd)));
  return a;
}

/// The notes' recursive Newton-Euler on the DAG, in the joint frames {j_i} (twists V = (omega, v)
/// of the frame origin, spatial inertias about it), over the tree (p = lambda(i), the parent):
///   V_i = Ad_{T_{i,p}} V_p + S_i qd_i,  Vd_i = Ad_{T_{i,p}} Vd_p + ad_{V_i} S_i qd_i + S_i qdd_i,
///   Vd_b = (wd_b, vd_b - R_0b^T gravity);  F_i = sum over children c of Ad_{T_{c,i}}^T F_c + G_i Vd_i - ad_{V_i}^T G_i V_i;
///   tau_i = S_i^T F_i + armature_i qdd_i; a floating base's rows are its own F_b (moment, force).
/// G: the inertias, grouped (grouped_inertias). Returns tau, nv x 1. With `base_wrench`, also the
/// wrench (moment, force) the robot takes from its base: a floating base's F_b, or on a fixed base
/// the root links' carried into {0} (the inertias then ungrouped, for the wrench to be the bodies').
matrix newton_euler(const model::Model& model, Dag& dag, const std::vector<Frame>& frames, const BaseMotion& base,
                    const GroupedInertias& G, const matrix& gravity, matrix* base_wrench = nullptr) {
  const auto n = static_cast<unsigned>(model.dof());
  const unsigned ov = base.floating ? 6 : 0;
  std::vector<matrix> f(n), m(n);
  std::vector<std::vector<unsigned>> children(n);
  // Each link's (w, wd) and classical acceleration a, for its children; the base's first.
  const matrix a_base = dag.node(base.vd.sub(base.Rt.mul(gravity)).add(cross(base.w, base.v)));
  std::vector<matrix> w(n), wd(n), a(n);
  const detail::LinkMotion B = detail::forward_motion(model, dag, frames, base, gravity, [&](unsigned i, const detail::LinkMotion& V) {
    const int up = model.joints[i].parent;
    if (up >= 0) children[static_cast<unsigned>(up)].push_back(i);
    const auto u = static_cast<unsigned>(up);
    a[i] = classical_acceleration(dag, model.joints[i], detail::joint_variables(model, static_cast<int>(i)), frames[i],
                                  up >= 0 ? w[u] : base.w, up >= 0 ? wd[u] : base.wd, up >= 0 ? a[u] : a_base, V);
    w[i] = V.w;
    wd[i] = V.wd;
    std::tie(m[i], f[i]) = body_wrench(dag, G.links[i], V.w, V.wd, a[i]);
  });
  matrix tau(n + ov, 1);
  for (unsigned ii = n; ii-- > 0;) {
    const model::Joint& j = model.joints[ii];
    // The wrench of each child link c in {j_i}: f = R f_c, m = R m_c + p x (R f_c). Children come
    // after their parent, so theirs are complete here.
    if (!children[ii].empty()) {
      matrix f_sum = f[ii], m_sum = m[ii];
      std::vector<matrix> Rfs;
      for (const unsigned c : children[ii]) Rfs.push_back(dag.node(frames[c].R.mul(f[c])));
      for (const matrix& Rf : Rfs) f_sum = f_sum.add(Rf);
      for (std::size_t k = 0; k < Rfs.size(); ++k) {
        const unsigned c = children[ii][k];
        m_sum = m_sum.add(frames[c].R.mul(m[c])).add(cross(frames[c].p, Rfs[k]));
      }
      f[ii] = dag.node(f_sum);
      m[ii] = dag.node(m_sum);
    }
    const matrix& f_i = f[ii];
    const matrix& m_i = m[ii];
    tau(ov + ii, 0) = dag.node(j.screw(0, 0) * m_i(0, 0) + j.screw(1, 0) * m_i(1, 0) + j.screw(2, 0) * m_i(2, 0) +
                          j.screw(3, 0) * f_i(0, 0) + j.screw(4, 0) * f_i(1, 0) + j.screw(5, 0) * f_i(2, 0) +
                          j.armature * detail::joint_variables(model, static_cast<int>(ii)).qdd);
  }
  if (base.floating || base_wrench) {
    // The base's own wrench and its root joints' links', in {b}.
    auto [m_b, f_b] = base.floating ? body_wrench(dag, G.base, B.w, B.wd, a_base) : std::pair{model::vec3(0, 0, 0), model::vec3(0, 0, 0)};
    for (unsigned c = 0; c < n; ++c) {
      if (model.joints[c].parent != -1) continue;
      const matrix Rf = dag.node(frames[c].R.mul(f[c]));
      f_b = f_b.add(Rf);
      m_b = m_b.add(frames[c].R.mul(m[c])).add(cross(frames[c].p, Rf));
    }
    if (base.floating)
      for (unsigned k = 0; k < 3; ++k) tau(k, 0) = dag.node(m_b(k, 0)), tau(k + 3, 0) = dag.node(f_b(k, 0));
    if (base_wrench) {
      *base_wrench = matrix(6, 1);
      for (unsigned k = 0; k < 3; ++k) (*base_wrench)(k, 0) = dag.node(m_b(k, 0)), (*base_wrench)(k + 3, 0) = dag.node(f_b(k, 0));
    }
  }
  return detail::contract_rows(model, dag, tau);  // G^T tau for coupled joints
}

/// The composite of a body carried across a joint frame {c} -> {p} (R, p: {c} in {p}): about
/// {p}'s origin, h' = R h + m p and I' = R I R^T + 2 (R h . p) 1 - R h p^T - p (R h)^T +
/// m ((p . p) 1 - p p^T).
Inertia carried(Dag& dag, const Inertia& G, const Frame& frame) {
  const matrix& R = frame.R;
  const matrix& p = frame.p;
  const matrix Rh = dag.node(R.mul(G.h));
  const matrix RI = dag.node(R.mul(G.I_o));
  const ex Rh_p = dot(Rh, p), pp = dot(p, p);
  Inertia out{matrix(3, 3), matrix(3, 1), G.mass};
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned k = r; k < 3; ++k) {
      ex RIRt = 0;
      for (unsigned a = 0; a < 3; ++a) RIRt += RI(r, a) * R(k, a);
      const ex diagonal = r == k ? 2 * Rh_p + G.mass * pp : ex(0);
      out.I_o(r, k) = out.I_o(k, r) =
          RIRt + diagonal - Rh(r, 0) * p(k, 0) - p(r, 0) * Rh(k, 0) - G.mass * p(r, 0) * p(k, 0);
    }
  out.h = R.mul(G.h).add(p.mul_scalar(G.mass));
  return out;
}

/// a + b, each entry a node.
Inertia sum(Dag& dag, const Inertia& a, const Inertia& b) {
  return {dag.node(a.I_o.add(b.I_o)), dag.node(a.h.add(b.h)), dag.node(a.mass + b.mass)};
}

/// M by the composite-rigid-body algorithm on the DAG, in the joint frames: each link's composite
/// inertia (its subtree's bodies, carried in from the leaves), F_j = Ic_j S_j, and F_j carried
/// toward the base gives M_ij = S_i . F_j for each ancestor i of j, and a floating base's six rows
/// (F_j in {b}; its own block the whole robot's composite inertia). One entry per ancestor pair.
/// With `base_rows`, also the map B from qd to the whole robot's spatial momentum (angular,
/// linear) about {b}'s origin in {b}'s axes ({0} on a fixed base), 6 x nv: a floating base's six
/// rows of M, or on a fixed base each F_j carried on into {0}.
matrix composite_rigid_body(const model::Model& model, Dag& dag, const std::vector<Frame>& frames, matrix* base_rows = nullptr) {
  const auto n = static_cast<unsigned>(model.dof());
  const bool floating = model.floating_base;
  const unsigned ov = floating ? 6 : 0;
  std::vector<Inertia> Ic;
  for (unsigned i = 0; i < n; ++i) Ic.push_back(inertia_about_origin(dag, model.joints[i].bodies()));
  Inertia Ib = floating ? inertia_about_origin(dag, {model.base}) : Inertia{};
  // Children after their parent: a composite is complete when it is carried.
  for (unsigned i = n; i-- > 0;) {
    const int up = model.joints[i].parent;
    Inertia& into = up >= 0 ? Ic[static_cast<unsigned>(up)] : Ib;
    if (up >= 0 || floating) into = sum(dag, into, carried(dag, Ic[i], frames[i]));
  }
  const auto axes = [&](unsigned i) {
    const model::Joint& j = model.joints[i];
    return std::pair{model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0)), model::vec3(j.screw(3, 0), j.screw(4, 0), j.screw(5, 0))};
  };
  matrix M(n + ov, n + ov);
  matrix B(6, n + ov);
  for (unsigned j = 0; j < n; ++j) {
    const auto [w, v] = axes(j);
    // F = Ic S = (I w + h x v, m v - h x w), the wrench (moment, force) about {j_j}'s origin.
    matrix moment = dag.node(Ic[j].I_o.mul(w).add(cross(Ic[j].h, v)));
    matrix force = dag.node(v.mul_scalar(Ic[j].mass).sub(cross(Ic[j].h, w)));
    M(ov + j, ov + j) = dag.node(dot(w, moment) + dot(v, force) + model.joints[j].armature);
    for (unsigned i = j;;) {
      const int up = model.joints[i].parent;
      if (up < 0 && !floating && !base_rows) break;
      // Into the parent's frame: f' = R f, m' = R m + p x f'.
      force = dag.node(frames[i].R.mul(force));
      moment = dag.node(frames[i].R.mul(moment).add(cross(frames[i].p, force)));
      if (up < 0) {
        for (unsigned k = 0; k < 3; ++k) {
          B(k, ov + j) = moment(k, 0);
          B(k + 3, ov + j) = force(k, 0);
          if (floating) {
            M(k, ov + j) = M(ov + j, k) = moment(k, 0);
            M(k + 3, ov + j) = M(ov + j, k + 3) = force(k, 0);
          }
        }
        break;
      }
      i = static_cast<unsigned>(up);
      const auto [w_i, v_i] = axes(i);
      M(ov + i, ov + j) = M(ov + j, ov + i) = dag.node(dot(w_i, moment) + dot(v_i, force));
    }
  }
  if (floating) {
    // The base's block: [[I, [h]x], [[h]x^T, m 1]] of the whole robot's composite about {b}'s origin.
    const matrix& h = Ib.h;
    const matrix hx(3, 3, GiNaC::lst{0, -h(2, 0), h(1, 0), h(2, 0), 0, -h(0, 0), -h(1, 0), h(0, 0), 0});
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < 3; ++k) {
        M(r, k) = Ib.I_o(r, k);
        M(r, k + 3) = hx(r, k);
        M(k + 3, r) = hx(r, k);
        M(r + 3, k + 3) = r == k ? Ib.mass : ex(0);
      }
    for (unsigned r = 0; r < 6; ++r)
      for (unsigned k = 0; k < 6; ++k) B(r, k) = M(r, k);
  }
  if (base_rows) *base_rows = detail::contract_columns(model, dag, B);
  return detail::contract_columns(model, dag, detail::contract_rows(model, dag, M));  // G^T M G for coupled joints
}

}  // namespace

namespace detail {

matrix newton_euler_tau(const model::Model& model, Dag& dag, const std::vector<Frame>& frames, const BaseMotion& base,
                        const std::vector<BodyInertia>& links, const BodyInertia& base_body, const matrix& gravity) {
  GroupedInertias G;
  const auto as_nodes = [&](const BodyInertia& b) { return Inertia{dag.node(b.I_o), dag.node(b.h), dag.node(b.mass)}; };
  for (const BodyInertia& b : links) G.links.push_back(as_nodes(b));
  G.base = as_nodes(base_body);
  return newton_euler(model, dag, frames, base, G, gravity);
}

}  // namespace detail

void check_derivable(const model::Model& model) {
  if (!model.depth_first())
    throw ModelError(model.name, "the joints are not in depth-first order (a parent before its children, each subtree's joints together)");
  for (int i = 0; i < model.dof(); ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    if (!j.mimic) continue;
    const int source = j.mimic->source;
    if (source < 0 || source >= model.dof() || model.joints[static_cast<std::size_t>(source)].mimic)
      throw ModelError(model.name, "joint " + std::to_string(i + 1) + " is coupled to joint " + std::to_string(source + 1) +
                                       ", which is not an independent joint of the robot");
  }
}

StructuredEquations derive_structured(const model::Model& model) {
  check_derivable(model);
  const int n = model.dof(), nc = model.coordinates();  // the joints; the independent ones
  const bool floating = model.floating_base;
  const int ov = floating ? 6 : 0, nv = model.nv();
  StructuredEquations eq;
  Dag& dag = eq.dag;
  const BaseMotion base = detail::register_variables(model, dag, eq.q, eq.qd, eq.qdd);
  const char* wrench_names[] = {"F_tip_mx", "F_tip_my", "F_tip_mz", "F_tip_fx", "F_tip_fy", "F_tip_fz"};
  const char* wrench_latex[] = {"m_{x}", "m_{y}", "m_{z}", "f_{x}", "f_{y}", "f_{z}"};
  for (int k = 0; k < 6; ++k)
    eq.F_tip.emplace_back(wrench_names[k], std::string("F^{\\mathrm{tip}}_{") + wrench_latex[k] + "}");

  // Kinematics, base to tips, in each joint frame {j_i}, from the parent's: a root joint's from
  // the base {b}, at rest on a fixed base.
  const matrix gravity_0 = dag.node(model.gravity);
  const matrix gravity_b = floating ? dag.node(base.Rt.mul(gravity_0)) : gravity_0;  // gravity in {b}
  const ex height_b = floating ? dag.node(dot(gravity_0, model::vec3(eq.q[0], eq.q[1], eq.q[2]))) : ex(0);
  std::vector<matrix> omegas, vs, gravities;  // per joint, in {j_i}; gravity: the gravity vector
  std::vector<ex> heights;                    // g . p_{0,i}: the origin of {j_i} against gravity
  // Reserved, so that the references into them below stay valid as they grow.
  for (auto* per_joint : {&omegas, &vs, &gravities}) per_joint->reserve(static_cast<std::size_t>(n));
  heights.reserve(static_cast<std::size_t>(n));
  ex K = 0, P = 0;
  if (floating) {
    const model::Body& b = model.base;
    const matrix v_com = dag.node(base.v.add(cross(base.w, b.com)));
    K += dag.node(b.mass * dot(v_com, v_com) / 2 + dot(base.w, b.inertia.mul(base.w)) / 2);
    P += dag.node(-b.mass * (height_b + dot(gravity_b, b.com)));
  }
  std::vector<Frame> frames;
  frames.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const auto up = static_cast<std::size_t>(j.parent);
    const matrix& omega_p = j.parent >= 0 ? omegas[up] : base.w;
    const matrix& v_p = j.parent >= 0 ? vs[up] : base.v;
    const matrix& gravity_p = j.parent >= 0 ? gravities[up] : gravity_b;
    const ex height_p = j.parent >= 0 ? heights[up] : height_b;
    const detail::JointVariables x = detail::joint_variables(model, i);
    const Frame& frame = frames.emplace_back(detail::joint_frame(dag, model, i));
    const matrix& p = frame.p;
    const matrix Rt = frame.R.transpose();
    const ex height = heights.emplace_back(dag.node(height_p + dot(gravity_p, p)));
    const matrix& gravity = gravities.emplace_back(dag.node(Rt.mul(gravity_p)));
    const matrix w_axis = model::vec3(j.screw(0, 0), j.screw(1, 0), j.screw(2, 0));
    const matrix v_axis = model::vec3(j.screw(3, 0), j.screw(4, 0), j.screw(5, 0));
    const matrix& v = vs.emplace_back(dag.node(Rt.mul(v_p.add(cross(omega_p, p))).add(v_axis.mul_scalar(x.qd))));
    const matrix& omega = omegas.emplace_back(dag.node(Rt.mul(omega_p).add(w_axis.mul_scalar(x.qd))));
    ex K_link = j.armature * x.qd * x.qd / 2, P_link = 0;
    for (const model::Body& b : j.bodies()) {
      const matrix v_com = dag.node(v.add(cross(omega, b.com)));
      K_link += b.mass * dot(v_com, v_com) / 2 + dot(omega, b.inertia.mul(omega)) / 2;
      P_link += -b.mass * (height + dot(gravity, b.com));
    }
    const ex K_i = dag.node(K_link);
    const ex P_i = dag.node(P_link);
    K += K_i;
    P += P_i;
  }
  eq.K = dag.node(K);
  eq.P = dag.node(P);

  // A tip's twist (omega, v) in its frame, and the virtual power of a wrench F_tip there.
  const auto tip_twist = [&](const model::Frame& tip) {
    const matrix& omega = tip.link >= 0 ? omegas[static_cast<std::size_t>(tip.link)] : base.w;
    const matrix& v = tip.link >= 0 ? vs[static_cast<std::size_t>(tip.link)] : base.v;
    const matrix Rt_tip = tip.pose.R.transpose();
    return std::pair{dag.node(Rt_tip.mul(omega)), dag.node(Rt_tip.mul(v.add(cross(omega, tip.pose.p))))};
  };
  const auto tip_power = [&](const model::Frame& tip) {
    const auto [omega_tip, v_tip] = tip_twist(tip);
    ex power = 0;
    for (unsigned k = 0; k < 3; ++k) power += eq.F_tip[k] * omega_tip(k, 0) + eq.F_tip[k + 3] * v_tip(k, 0);
    return dag.node(power);
  };
  const ex power = tip_power(model.tip());

  const auto unv = static_cast<unsigned>(nv);
  eq.g = matrix(unv, 1);
  eq.tau = matrix(unv, 1);
  eq.tip.assign(model.tips.size(), matrix(unv, 1));
  eq.friction = matrix(unv, 1);
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    // A coupled joint's friction acts on its own rate, and enters its coordinate's row G^T'd.
    const ex qd = detail::joint_variables(model, i).qd;
    const auto r = static_cast<unsigned>(ov + model.coordinate(i));
    eq.friction(r, 0) = eq.friction(r, 0) + model.multiplier(i) * (j.viscous * qd + j.coulomb * GiNaC::csgn(qd));
  }
  // Lagrange's equations by one reverse sweep of K and one forward time derivative. A floating
  // base's velocities are quasi-velocities (the twist in {b}, not the rates of its coordinates),
  // for which Lagrange's equations take other terms: there Newton-Euler alone gives tau, c and g.
  std::vector<ex> dK, dK_all, dP, inertial;  // inertial: d/dt dK/dqd - dK/dq = M qdd + c
  if (!floating) {
    std::vector<GiNaC::symbol> q_and_qd = eq.q;
    q_and_qd.insert(q_and_qd.end(), eq.qd.begin(), eq.qd.end());
    dK_all = dag.gradient(eq.K, q_and_qd);
    dP = dag.gradient(eq.P, eq.q);
  } else {
    dK = dag.gradient(eq.K, eq.qd);
  }
  const std::vector<ex> dW = dag.gradient(power, eq.qd);
  for (unsigned u = 0; u < unv; ++u) eq.tip[0](u, 0) = dW[u];
  if (!floating) {
    // Lagrange's equations in the independent coordinates: K and P are functions of them alone
    // (a coupled joint's angle is its source's through the coupling), so these rows are G^T's.
    for (int i = 0; i < nc; ++i) {
      const auto u = static_cast<unsigned>(i);
      inertial.push_back(dag.node(dag.time_derivative(dK_all[u + static_cast<unsigned>(nc)]) - dK_all[u]));
      eq.g(u, 0) = dP[u];
      eq.tau(u, 0) = dag.node(inertial.back() + dP[u]);
    }
    dK.assign(dK_all.begin() + nc, dK_all.end());
  }
  const GroupedInertias grouped = grouped_inertias(model, dag);
  eq.tau_newton_euler = newton_euler(model, dag, frames, base, grouped, model.gravity);
  eq.M_composite = composite_rigid_body(model, dag, frames);
  GiNaC::exmap at_rest, still;  // qdd = 0; qd = qdd = 0
  for (unsigned k = 0; k < unv; ++k) {
    at_rest[eq.qdd[k]] = 0;
    still[eq.qdd[k]] = 0;
    still[eq.qd[k]] = 0;
  }
  {
    const matrix no_gravity = newton_euler(model, dag, frames, base, grouped, model::vec3(0, 0, 0));
    std::vector<ex> tau_ne, c_ne;
    for (unsigned k = 0; k < unv; ++k) {
      tau_ne.push_back(eq.tau_newton_euler(k, 0));
      c_ne.push_back(no_gravity(k, 0));
    }
    const std::vector<ex> c = dag.substitute(c_ne, at_rest), g = dag.substitute(tau_ne, still),
                          h = dag.substitute(tau_ne, at_rest);
    eq.c_newton_euler = matrix(unv, 1);
    eq.g_newton_euler = matrix(unv, 1);
    eq.h_newton_euler = matrix(unv, 1);
    for (unsigned u = 0; u < unv; ++u)
      eq.c_newton_euler(u, 0) = c[u], eq.g_newton_euler(u, 0) = g[u], eq.h_newton_euler(u, 0) = h[u];
  }
  if (floating) {
    eq.tau = eq.tau_newton_euler;
    eq.g = eq.g_newton_euler;
  }
  const std::vector<ex> c = floating ? std::vector<ex>() : dag.substitute(inertial, at_rest);
  eq.c = floating ? eq.c_newton_euler : matrix(unv, 1);
  eq.M = matrix(unv, unv);
  eq.has_coriolis_matrix = !floating;
  eq.C = matrix(unv, unv);
  for (unsigned r = 0; r < unv; ++r) {
    if (!floating) eq.c(r, 0) = c[r];
    for (unsigned k = r; k < unv; ++k) eq.M(r, k) = eq.M(k, r) = dag.diff(dK[r], eq.qd[k]);
    if (!floating)
      for (unsigned k = 0; k < unv; ++k) eq.C(r, k) = dag.node(dag.diff(c[r], eq.qd[k]) / 2);
  }
  // The other tips' wrench torques, after everything else (a chain's DAG is as it was with one tip).
  for (std::size_t t = 1; t < model.tips.size(); ++t) {
    const std::vector<ex> dW_t = dag.gradient(tip_power(model.tips[t]), eq.qd);
    for (unsigned u = 0; u < unv; ++u) eq.tip[t](u, 0) = dW_t[u];
  }
  if (floating) eq.gravity_base = gravity_b;
  // The tips' poses in {0}, T_{0,i} = T_{0,p} T_{p,i} from the base (T_{0,b} from q for a floating
  // base), and their twists in their own frames.
  std::vector<Frame> in_base(static_cast<std::size_t>(n));
  const Frame base_pose{floating ? dag.node(base.Rt.transpose()) : model::identity3(),
                        floating ? model::vec3(eq.q[0], eq.q[1], eq.q[2]) : model::vec3(0, 0, 0)};
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
    const Frame& up = j.parent >= 0 ? in_base[static_cast<std::size_t>(j.parent)] : base_pose;
    const Frame& local = frames[static_cast<std::size_t>(i)];
    in_base[static_cast<std::size_t>(i)] = Frame{dag.node(up.R.mul(local.R)), dag.node(up.p.add(up.R.mul(local.p)))};
  }
  for (const model::Frame& tip : model.tips) {
    const Frame& link = tip.link >= 0 ? in_base[static_cast<std::size_t>(tip.link)] : base_pose;
    const auto [omega_tip, v_tip] = tip_twist(tip);
    matrix V(6, 1);
    for (unsigned k = 0; k < 3; ++k) V(k, 0) = omega_tip(k, 0), V(k + 3, 0) = v_tip(k, 0);
    eq.tip_kinematics.push_back({dag.node(link.R.mul(tip.pose.R)), dag.node(link.p.add(link.R.mul(tip.pose.p))), V});
  }
  // The centre of mass in {0}: every body's first moment m (p + R c), over the total mass.
  matrix first = model::vec3(0, 0, 0);
  ex mass = 0;
  const auto add_body = [&](const Frame& at, const model::Body& b) {
    first = first.add(at.p.add(at.R.mul(b.com)).mul_scalar(b.mass));
    mass += b.mass;
  };
  if (floating) add_body(base_pose, model.base);
  for (int i = 0; i < n; ++i)
    for (const model::Body& b : model.joints[static_cast<std::size_t>(i)].bodies()) add_body(in_base[static_cast<std::size_t>(i)], b);
  eq.total_mass = dag.node(mass);
  eq.center_of_mass = eq.total_mass.is_zero() ? first : dag.node(first.mul_scalar(dag.node(1 / eq.total_mass)));

  // The momentum and the tips' points, in axes parallel to {b} (StructuredEquations::R_0b): the
  // joint frames in {b}, in_base itself on a fixed base.
  std::vector<Frame> in_b = in_base;
  if (floating)
    for (int i = 0; i < n; ++i) {
      const model::Joint& j = model.joints[static_cast<std::size_t>(i)];
      const Frame& local = frames[static_cast<std::size_t>(i)];
      if (j.parent < 0) {
        in_b[static_cast<std::size_t>(i)] = local;
        continue;
      }
      const Frame& up = in_b[static_cast<std::size_t>(j.parent)];
      in_b[static_cast<std::size_t>(i)] = Frame{dag.node(up.R.mul(local.R)), dag.node(up.p.add(up.R.mul(local.p)))};
    }
  eq.R_0b = floating ? base_pose.R : model::identity3();
  eq.omega_b = base.w;
  // The centre of mass in {b}, and the momentum about {b}'s origin as B qd (the composite
  // inertias' F_j carried to the base) and its rate at qdd = 0 without gravity (Newton-Euler's
  // wrench from the base, with the bodies' own inertias): what the centroidal functions read.
  matrix first_b = model::vec3(0, 0, 0);
  const auto first_moment = [&](const Frame& at, const model::Body& b) { first_b = first_b.add(at.p.add(at.R.mul(b.com)).mul_scalar(b.mass)); };
  if (floating) first_moment(Frame{model::identity3(), model::vec3(0, 0, 0)}, model.base);
  for (int i = 0; i < n; ++i)
    for (const model::Body& b : model.joints[static_cast<std::size_t>(i)].bodies()) first_moment(in_b[static_cast<std::size_t>(i)], b);
  eq.com_b = eq.total_mass.is_zero() ? model::vec3(0, 0, 0) : dag.node(first_b.mul_scalar(dag.node(1 / eq.total_mass)));
  composite_rigid_body(model, dag, frames, &eq.momentum_rows);
  GroupedInertias own;
  for (int i = 0; i < n; ++i) own.links.push_back(inertia_about_origin(dag, model.joints[static_cast<std::size_t>(i)].bodies()));
  if (floating) own.base = inertia_about_origin(dag, {model.base});
  matrix wrench(6, 1);
  newton_euler(model, dag, frames, base, own, model::vec3(0, 0, 0), &wrench);
  std::vector<ex> entries;
  for (unsigned k = 0; k < 6; ++k) entries.push_back(wrench(k, 0));
  const std::vector<ex> at_rest_entries = dag.substitute(entries, at_rest);
  for (unsigned k = 0; k < 6; ++k) eq.momentum_rate(k, 0) = at_rest_entries[k];
  // Each tip's origin's velocity in {b}'s axes: R_{b,tip} v_tip.
  for (std::size_t t = 0; t < model.tips.size(); ++t) {
    const model::Frame& tip = model.tips[t];
    const Frame& link = tip.link >= 0 ? in_b[static_cast<std::size_t>(tip.link)] : Frame{model::identity3(), model::vec3(0, 0, 0)};
    const matrix& V = eq.tip_kinematics[t].V;
    eq.tip_velocity_b.push_back(dag.node(link.R.mul(tip.pose.R).mul(model::vec3(V(3, 0), V(4, 0), V(5, 0)))));
  }
  return eq;
}

}  // namespace eomgen::symbolic
