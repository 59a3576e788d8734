#include "symbolic/regressor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <string>

#include "error.hpp"
#include "symbolic/newton_euler.hpp"
#include "symbolic/structured.hpp"

namespace eomgen::symbolic {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::numeric;
using detail::cross;

namespace {

using Kind = StandardParameter::Kind;

struct KindInfo {
  const char* suffix;  // of the parameter's name: "link2.mcx"
  const char* text;    // the symbol's base: mcx2
  const char* latex;   // its LaTeX with {} for the index
};

const KindInfo& info(Kind k) {
  static const KindInfo table[] = {
      {"m", "m", "m_{{{}}}"},          {"mcx", "mcx", "(mc_{{x}})_{{{}}}"}, {"mcy", "mcy", "(mc_{{y}})_{{{}}}"},
      {"mcz", "mcz", "(mc_{{z}})_{{{}}}"}, {"Ixx", "Ixx", "I_{{xx,{}}}"},       {"Ixy", "Ixy", "I_{{xy,{}}}"},
      {"Iyy", "Iyy", "I_{{yy,{}}}"},   {"Ixz", "Ixz", "I_{{xz,{}}}"},       {"Iyz", "Iyz", "I_{{yz,{}}}"},
      {"Izz", "Izz", "I_{{zz,{}}}"},   {"armature", "Ia", "I_{{a,{}}}"},      {"viscous", "fv", "f_{{v,{}}}"},
      {"coulomb", "fc", "f_{{c,{}}}"},     {"offset", "off", "\\tau_{{0,{}}}"},
  };
  return table[static_cast<int>(k)];
}

StandardParameter make_parameter(Kind kind, int body, const std::string& owner, const std::string& index, const ex& value) {
  const KindInfo& k = info(kind);
  return {kind, body, owner + "." + k.suffix, GiNaC::symbol(std::string(k.text) + index, fmt::format(fmt::runtime(k.latex), index)),
          value};
}

/// The ten standard parameters of a body (mass, first moments, inertia about the frame origin).
std::vector<ex> body_parameters(const model::Body& b) {
  const matrix& c = b.com;
  const ex cc = detail::dot(c, c);
  const auto I_o = [&](unsigned r, unsigned k) {
    return b.inertia(r, k) + b.mass * ((r == k ? cc : ex(0)) - c(r, 0) * c(k, 0));
  };
  return {b.mass, b.mass * c(0, 0), b.mass * c(1, 0), b.mass * c(2, 0), I_o(0, 0), I_o(0, 1), I_o(1, 1), I_o(0, 2), I_o(1, 2), I_o(2, 2)};
}

/// A_j: the body's wrench G Vd - ad_V^T G V (moment, force) as a 6 x 10 matrix in its standard
/// parameters, from the twist and acceleration in its frame.
matrix body_wrench_matrix(Dag& dag, const detail::LinkMotion& V) {
  std::vector<GiNaC::symbol> p(10);
  const matrix I(3, 3, GiNaC::lst{p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]});
  const matrix h = model::vec3(p[1], p[2], p[3]);
  const matrix P_w = I.mul(V.w).add(cross(h, V.v));
  const matrix P_v = V.v.mul_scalar(p[0]).sub(cross(h, V.w));
  const matrix m = I.mul(V.wd).add(cross(h, V.vd)).add(cross(V.w, P_w)).add(cross(V.v, P_v));
  const matrix f = V.vd.mul_scalar(p[0]).sub(cross(h, V.wd)).add(cross(V.w, P_v));
  matrix A(6, 10);
  for (unsigned r = 0; r < 6; ++r) {
    const ex e = (r < 3 ? m(r, 0) : f(r - 3, 0)).expand();
    for (unsigned c = 0; c < 10; ++c) A(r, c) = dag.node(e.coeff(p[c], 1));
  }
  return A;
}

/// A motion vector S = (w, v) in a parent frame, carried into the child frame {j_i}: (R^T w, R^T (v + w x p)).
matrix carried(Dag& dag, const detail::Frame& frame, const matrix& S) {
  const matrix w = model::vec3(S(0, 0), S(1, 0), S(2, 0)), v = model::vec3(S(3, 0), S(4, 0), S(5, 0));
  const matrix Rt = frame.R.transpose();
  const matrix w_c = dag.node(Rt.mul(w)), v_c = dag.node(Rt.mul(v.add(cross(w, frame.p))));
  return matrix(6, 1, GiNaC::lst{w_c(0, 0), w_c(1, 0), w_c(2, 0), v_c(0, 0), v_c(1, 0), v_c(2, 0)});
}

}  // namespace

StandardParameter offset_parameter(const model::Model& model, int joint, int coordinate) {
  return make_parameter(Kind::offset, joint, model.joints.at(static_cast<std::size_t>(joint)).name.raw(), std::to_string(coordinate + 1), 0);
}

matrix dynamics_of_parameters(Regressor& reg, const model::Model& model, const std::vector<ex>& pi) {
  if (pi.size() != reg.parameters.size()) throw std::logic_error("dynamics_of_parameters: pi is not of the regressor's parameters");
  const auto n = static_cast<unsigned>(model.dof());
  const unsigned ov = model.floating_base ? 6 : 0;
  model::Model m = model;  // the joints' armature from pi
  for (model::Joint& j : m.joints) j.armature = 0;
  std::vector<detail::BodyInertia> links(n);
  detail::BodyInertia base_body;
  std::vector<ex> viscous(n, 0), coulomb(n, 0);
  for (std::size_t c = 0; c < pi.size(); ++c) {
    const StandardParameter& par = reg.parameters[c];
    const ex& v = pi[c];
    detail::BodyInertia& b = par.body < 0 ? base_body : links.at(static_cast<unsigned>(par.body));
    const auto symmetric = [&](unsigned i, unsigned k) { b.I_o(i, k) = v, b.I_o(k, i) = v; };
    switch (par.kind) {
      case Kind::mass: b.mass = v; break;
      case Kind::first_moment_x: b.h(0, 0) = v; break;
      case Kind::first_moment_y: b.h(1, 0) = v; break;
      case Kind::first_moment_z: b.h(2, 0) = v; break;
      case Kind::Ixx: symmetric(0, 0); break;
      case Kind::Ixy: symmetric(0, 1); break;
      case Kind::Iyy: symmetric(1, 1); break;
      case Kind::Ixz: symmetric(0, 2); break;
      case Kind::Iyz: symmetric(1, 2); break;
      case Kind::Izz: symmetric(2, 2); break;
      case Kind::armature: m.joints.at(static_cast<unsigned>(par.body)).armature = v; break;
      case Kind::viscous: viscous.at(static_cast<unsigned>(par.body)) = v; break;
      case Kind::coulomb: coulomb.at(static_cast<unsigned>(par.body)) = v; break;
      case Kind::offset: throw std::logic_error("dynamics_of_parameters: a torque offset is identification's alone");
    }
  }
  matrix tau = detail::newton_euler_tau(m, reg.dag, reg.frames, reg.base, links, base_body, model.gravity);
  matrix friction(n + ov, 1);
  bool any = false;
  for (unsigned i = 0; i < n; ++i) {
    if (viscous[i].is_zero() && coulomb[i].is_zero()) continue;
    const detail::JointVariables x = detail::joint_variables(model, static_cast<int>(i));
    friction(ov + i, 0) = viscous[i] * x.qd + coulomb[i] * GiNaC::csgn(x.qd);
    any = true;
  }
  if (any) tau = reg.dag.node(tau.add(detail::contract_rows(model, reg.dag, friction)));
  return tau;
}

Regressor derive_regressor(const model::Model& model, const RegressorOptions& options) {
  check_derivable(model);
  Regressor r;
  Dag& dag = r.dag;
  const detail::BaseMotion base = detail::register_variables(model, dag, r.q, r.qd, r.qdd);
  const auto n = static_cast<unsigned>(model.dof());
  const unsigned ov = model.floating_base ? 6 : 0, nv = n + ov;
  std::vector<detail::Frame> frames;
  for (int i = 0; i < model.dof(); ++i) frames.push_back(detail::joint_frame(dag, model, i));
  std::vector<matrix> A(n);
  const detail::LinkMotion B = detail::forward_motion(model, dag, frames, base, model.gravity,
                                                      [&](unsigned i, const detail::LinkMotion& V) { A[i] = body_wrench_matrix(dag, V); });

  // The columns: the bodies' ten each (a floating base's first), then the joints' friction.
  std::vector<std::pair<int, unsigned>> blocks;  // body, first column
  const auto add_body = [&](int body, const std::string& owner, const std::string& index, const std::vector<model::Body>& bodies) {
    blocks.emplace_back(body, static_cast<unsigned>(r.parameters.size()));
    std::vector<ex> values(10, 0);  // a link's bodies' sum: the parameters are linear in them
    for (const model::Body& b : bodies) {
      const std::vector<ex> one = body_parameters(b);
      for (int k = 0; k < 10; ++k) values[k] += one[k];
    }
    for (int k = 0; k < 10; ++k) r.parameters.push_back(make_parameter(static_cast<Kind>(k), body, owner, index, values[k]));
  };
  if (model.floating_base) add_body(-1, "base", "b", {model.base});
  for (unsigned i = 0; i < n; ++i) add_body(static_cast<int>(i), model.joints[i].link_name.raw(), std::to_string(i + 1), model.joints[i].bodies());
  struct FrictionColumn {
    unsigned joint;
    ex entry;
  };
  std::vector<FrictionColumn> friction;
  for (unsigned i = 0; i < n; ++i) {
    const model::Joint& j = model.joints[i];
    const detail::JointVariables x = detail::joint_variables(model, static_cast<int>(i));
    const std::string index = std::to_string(i + 1);
    if (options.armature || !j.armature.is_zero()) {
      r.parameters.push_back(make_parameter(Kind::armature, static_cast<int>(i), j.name.raw(), index, j.armature));
      friction.push_back({i, x.qdd});
    }
    if (options.viscous || !j.viscous.is_zero()) {
      r.parameters.push_back(make_parameter(Kind::viscous, static_cast<int>(i), j.name.raw(), index, j.viscous));
      friction.push_back({i, x.qd});
    }
    if (options.coulomb || !j.coulomb.is_zero()) {
      r.parameters.push_back(make_parameter(Kind::coulomb, static_cast<int>(i), j.name.raw(), index, j.coulomb));
      friction.push_back({i, GiNaC::csgn(x.qd)});
    }
  }
  r.Y = matrix(nv, static_cast<unsigned>(r.parameters.size()));
  r.frames = frames;
  r.base = base;

  // Row `row` of block `body`: the row's axis carried into the body's frame, dotted with A_body.
  const auto fill = [&](unsigned row, unsigned body_column, const matrix& axis, const matrix& A_body) {
    for (unsigned c = 0; c < 10; ++c) {
      ex e = 0;
      for (unsigned k = 0; k < 6; ++k) e += axis(k, 0) * A_body(k, c);
      r.Y(row, body_column + c) = dag.node(e);
    }
  };
  const unsigned first_link = model.floating_base ? 1 : 0;
  // A row's axis (a joint's screw, or a unit twist of the floating base) in the frame of each
  // body it moves, from the frame it is stated in down the subtree.
  const auto spread = [&](unsigned row, int from, const matrix& axis_in_from) {
    std::vector<matrix> axis(n);
    std::vector<int> moved;  // the bodies the row's axis moves: from's subtree, or every link for the base
    if (from >= 0) {
      moved = model.subtree(from);
    } else {
      for (unsigned j = 0; j < n; ++j) moved.push_back(static_cast<int>(j));
    }
    for (const int jj : moved) {
      const auto j = static_cast<unsigned>(jj);
      const int p = model.joints[j].parent;
      axis[j] = jj == from ? axis_in_from : carried(dag, frames[j], p >= 0 && jj != from ? axis[static_cast<unsigned>(p)] : axis_in_from);
      fill(row, blocks[first_link + j].second, axis[j], A[j]);
    }
  };
  if (model.floating_base) {
    const matrix A_base = body_wrench_matrix(dag, B);
    for (unsigned k = 0; k < 6; ++k) {
      matrix e(6, 1);
      e(k, 0) = 1;
      fill(k, 0, e, A_base);
      spread(k, -1, e);
    }
  }
  for (unsigned i = 0; i < n; ++i) spread(ov + i, static_cast<int>(i), model.joints[i].screw);
  const unsigned first_friction = 10 * (n + first_link);
  for (std::size_t k = 0; k < friction.size(); ++k)
    r.Y(ov + friction[k].joint, first_friction + static_cast<unsigned>(k)) = friction[k].entry;
  // Rows of joint space so far: a coupled robot's are G^T those, one per independent coordinate
  // (the columns stay the bodies' and the joints' own).
  r.Y = detail::contract_rows(model, dag, r.Y);
  return r;
}

}  // namespace eomgen::symbolic

namespace eomgen::symbolic {

namespace {

/// An exact number for a double as written: its shortest decimal as a rational (0.4318 ->
/// 2159/5000), so that a description's decimals combine exactly.
numeric rational_of(double x) {
  if (x == std::floor(x) && std::abs(x) < 1e15) return numeric(static_cast<long>(x));
  const std::string text = model::shortest_decimal(x);
  const std::size_t e = text.find_first_of("eE");
  std::string mantissa = text.substr(0, e);
  const long exponent = e == std::string::npos ? 0 : std::strtol(text.c_str() + e + 1, nullptr, 10);
  const bool negative = !mantissa.empty() && mantissa[0] == '-';
  if (negative) mantissa.erase(0, 1);
  long scale = exponent;
  if (const std::size_t dot = mantissa.find('.'); dot != std::string::npos) {
    scale -= static_cast<long>(mantissa.size() - dot - 1);
    mantissa.erase(dot, 1);
  }
  numeric value(mantissa.c_str());  // digits only: an integer
  const numeric ten(10);
  value = scale >= 0 ? value * ten.power(numeric(scale)) : value / ten.power(numeric(-scale));
  return negative ? -value : value;
}

/// Y's entries at one state, exactly: variables rational, sines and cosines rational on the unit
/// circle (2t/(1+t^2), (1-t^2)/(1+t^2)), the description's decimals as rationals. A sine of a
/// constant angle that is not a right angle makes the values floats of `digits` digits instead.
class ExactEvaluator {
 public:
  /// `symbolic`: the parameters' values hold symbols, so values are polynomials in them, expanded.
  ExactEvaluator(const Dag& dag, GiNaC::exmap parameters, bool symbolic = false)
      : symbolic_(symbolic), dag_(dag), parameters_(std::move(parameters)) {}

  /// Values at the state `variables` (q, qd, qdd symbols -> rationals; trig leaves set from t).
  std::vector<ex> operator()(const std::vector<ex>& entries, const GiNaC::exmap& leaves) {
    leaves_ = leaves;
    nodes_.clear();
    std::vector<ex> out;
    out.reserve(entries.size());
    for (const ex& e : entries) out.push_back(value(e));
    return out;
  }
  bool exact() const { return exact_; }

 private:
  ex value(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) {
      const numeric& x = GiNaC::ex_to<numeric>(e);
      return x.is_rational() ? ex(x) : ex(rational_of(x.to_double()));
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      if (dag_.is_node(e)) {
        const std::size_t i = dag_.index(e);
        if (const auto it = nodes_.find(i); it != nodes_.end()) return it->second;
        const ex v = value(dag_.definition(i));
        nodes_.emplace(i, v);
        return v;
      }
      if (const auto it = leaves_.find(e); it != leaves_.end()) return it->second;
      if (const auto it = parameters_.find(e); it != parameters_.end()) return it->second;
      // A coupled joint's sine or cosine not set by the state: of its angle's value (its source's
      // q of the state, the parameters' values), a float unless that is rational and the result too.
      if (const auto coupled = dag_.coupled_leaf(e)) {
        const Dag::CoupledAngle& a = dag_.coupled_angles()[static_cast<std::size_t>(coupled->first)];
        const ex angle = value(a.multiplier) * value(a.q) + value(a.offset);
        const ex v = coupled->second ? GiNaC::sin(angle) : GiNaC::cos(angle);
        leaves_[e] = symbolic_ ? v : inexact_if_needed(v);
        return leaves_[e];
      }
      throw std::logic_error("base parameters: no value for " + GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    }
    if (GiNaC::is_a<GiNaC::add>(e)) {
      ex s = 0;
      for (std::size_t k = 0; k < e.nops(); ++k) s += value(e.op(k));
      return symbolic_ ? s.expand() : s;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      ex p = 1;
      for (std::size_t k = 0; k < e.nops(); ++k) p *= value(e.op(k));
      return symbolic_ ? p.expand() : p;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const ex p = GiNaC::pow(value(e.op(0)), value(e.op(1)));
      return symbolic_ ? p.expand() : inexact_if_needed(p);
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      const ex x = value(e.op(0));
      if (name == "csgn") return GiNaC::csgn(x);
      if (name == "sin") return inexact_if_needed(GiNaC::sin(x));
      if (name == "cos") return inexact_if_needed(GiNaC::cos(x));
      if (name == "abs") return GiNaC::abs(x);
      throw std::logic_error("base parameters: cannot evaluate " + name);
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) return inexact_if_needed(e);
    throw std::logic_error("base parameters: cannot evaluate an expression of this kind");
  }
  /// A value that is not a rational number (sin 0.3, sqrt 2, pi) as a float, unless it holds symbols.
  ex inexact_if_needed(const ex& v) {
    if (GiNaC::is_a<numeric>(v) && GiNaC::ex_to<numeric>(v).is_rational()) return v;
    if (symbolic_ && !GiNaC::is_a<numeric>(v.evalf())) return v;
    exact_ = false;
    return v.evalf();
  }

  bool symbolic_;
  const Dag& dag_;
  GiNaC::exmap parameters_, leaves_;
  std::map<std::size_t, ex> nodes_;
  bool exact_ = true;
};

/// A random state: q, qd, qdd rational, trig leaves on the unit circle, as a leaf map.
GiNaC::exmap random_state(const Regressor& r, std::mt19937& rng) {
  std::uniform_int_distribution<int> small(-9, 9), positive(1, 9);
  const auto nonzero = [&] {
    int v = 0;
    while (v == 0) v = small(rng);
    return v;
  };
  GiNaC::exmap values;
  const Dag& dag = r.dag;
  for (int k = 0; k < dag.joints(); ++k) {
    values[dag.q(k)] = numeric(nonzero(), positive(rng));
    values[dag.qd(k)] = numeric(nonzero(), positive(rng));
    values[dag.qdd(k)] = numeric(nonzero(), positive(rng));
    if (dag.has_trig(k)) {
      const numeric t(nonzero(), positive(rng) + 10);
      values[dag.sin_leaf(k)] = 2 * t / (1 + t * t);
      values[dag.cos_leaf(k)] = (1 - t * t) / (1 + t * t);
    }
  }
  // A coupled joint's angle a q + b where it is its source's q or -q (a = +-1, b = 0): its sine
  // and cosine exactly from the source's. Any other is the evaluator's to compute (a float).
  for (const Dag::CoupledAngle& a : dag.coupled_angles()) {
    if (!dag.has_trig(a.joint) || !a.offset.is_zero() || !(a.multiplier.is_equal(1) || a.multiplier.is_equal(-1))) continue;
    values[a.s] = a.multiplier * values[dag.sin_leaf(a.joint)];
    values[a.c] = values[dag.cos_leaf(a.joint)];
  }
  // A floating base's pose: a unit quaternion with rational entries ((a, b, c, d) / |.| squared
  // is not rational; use the rotation of a rational Cayley vector's quaternion scaled: any
  // rational (x, y, z, w) with x^2 + y^2 + z^2 + w^2 = 1, from two unit-circle points).
  if (r.q.size() > r.qd.size()) {
    const numeric t1(nonzero(), positive(rng) + 10), t2(nonzero(), positive(rng) + 10), t3(nonzero(), positive(rng) + 10);
    const numeric c1 = (1 - t1 * t1) / (1 + t1 * t1), s1 = 2 * t1 / (1 + t1 * t1);
    const numeric c2 = (1 - t2 * t2) / (1 + t2 * t2), s2 = 2 * t2 / (1 + t2 * t2);
    const numeric c3 = (1 - t3 * t3) / (1 + t3 * t3), s3 = 2 * t3 / (1 + t3 * t3);
    const numeric quaternion[4] = {c1 * c2, c1 * s2, s1 * c3, s1 * s3};  // a point of the unit 3-sphere
    for (int k = 0; k < 3; ++k) values[r.q[static_cast<std::size_t>(k)]] = numeric(nonzero(), positive(rng));
    for (int k = 0; k < 4; ++k) values[r.q[static_cast<std::size_t>(3 + k)]] = quaternion[k];
  }
  return values;
}

bool is_zero_value(const ex& v, bool exact, const numeric& tolerance) {
  if (exact) return v.is_zero();
  return GiNaC::abs(GiNaC::ex_to<numeric>(v)) <= tolerance;
}

/// Rows in reduced row echelon form over the columns in order (unique for their row space): a
/// row's first entry is 1 in its pivot column, which is zero in every other row.
struct Echelon {
  std::vector<std::vector<numeric>> rows;
  std::vector<unsigned> pivots;
  bool exact = true;
  numeric tolerance = 0;

  /// Adds a row; true if the rank grew.
  bool add(std::vector<numeric> row) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const numeric f = row[pivots[k]];
      if (f.is_zero()) continue;
      for (std::size_t c = 0; c < row.size(); ++c)
        if (!rows[k][c].is_zero()) row[c] -= f * rows[k][c];
      row[pivots[k]] = 0;
    }
    unsigned pivot = 0;
    if (!exact)
      for (numeric& x : row)
        if (GiNaC::abs(x) <= tolerance) x = 0;
    while (pivot < row.size() && row[pivot].is_zero()) ++pivot;
    if (pivot == row.size()) return false;
    const numeric inverse = numeric(1) / row[pivot];
    for (numeric& x : row)
      if (!x.is_zero()) x *= inverse;
    row[pivot] = 1;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const numeric f = rows[k][pivot];
      if (f.is_zero()) continue;
      for (std::size_t c = 0; c < row.size(); ++c)
        if (!row[c].is_zero()) rows[k][c] -= f * row[c];
      rows[k][pivot] = 0;
    }
    // Keep the rows ordered by pivot column.
    const auto at = std::upper_bound(pivots.begin(), pivots.end(), pivot) - pivots.begin();
    pivots.insert(pivots.begin() + at, pivot);
    rows.insert(rows.begin() + at, std::move(row));
    return true;
  }
};

std::vector<numeric> numeric_row(const std::vector<ex>& values, std::size_t first, std::size_t count) {
  std::vector<numeric> row;
  row.reserve(count);
  for (std::size_t c = 0; c < count; ++c) row.push_back(GiNaC::ex_to<numeric>(values[first + c]));
  return row;
}

/// The order in which the columns are offered to the row reduction, which keeps a column where
/// it is independent of those before it and writes the later ones in terms of it: per body its
/// inertia, then its first moments, then its mass, so that what a joint's axis cannot see is
/// grouped into the inertias (Khalil and Gautier's ZZR_1 = ZZ_1 + YY_2 + ..., XXR_j = XX_j - YY_j),
/// not the inertias into the masses; bodies from the base out, and friction last.
std::vector<unsigned> reduction_order(const Regressor& r) {
  std::vector<unsigned> order(r.parameters.size());
  const auto rank = [&](unsigned c) {
    const StandardParameter& p = r.parameters[c];
    const int kind = static_cast<int>(p.kind);
    if (kind >= static_cast<int>(Kind::armature)) return std::pair{1 << 20, static_cast<int>(c)};
    const int within = kind >= static_cast<int>(Kind::Ixx) ? kind - static_cast<int>(Kind::Ixx)        // inertia 0..5
                       : kind == static_cast<int>(Kind::mass) ? 9 : 6 + kind - 1;                       // first moments 6..8, mass 9
    return std::pair{p.body, within};
  };
  for (unsigned c = 0; c < order.size(); ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return rank(a) < rank(b); });
  return order;
}

/// Restores GiNaC's precision when it goes out of scope.
struct DigitsScope {
  long saved = GiNaC::Digits;
  explicit DigitsScope(long digits) { GiNaC::Digits = digits; }
  ~DigitsScope() { GiNaC::Digits = saved; }
  DigitsScope(const DigitsScope&) = delete;
  DigitsScope& operator=(const DigitsScope&) = delete;
};

}  // namespace

namespace {

/// Y = Y_b K at one state, exactly, for the values of Y there.
bool groups_exactly(const std::vector<ex>& values, const BaseParameters& base, const matrix& K, unsigned nv, unsigned P) {
  for (unsigned i = 0; i < nv; ++i)
    for (unsigned c = 0; c < P; ++c) {
      ex grouped = 0;
      for (unsigned k = 0; k < K.rows(); ++k) grouped += values[std::size_t{i} * P + static_cast<unsigned>(base.independent[k])] * K(k, c);
      if (!(values[std::size_t{i} * P + c] - grouped).expand().is_zero()) return false;
    }
  return true;
}

/// K over the description's parameters where Y depends on them (a symbolic description's
/// lengths: beta = I_zz1 + L_1^2 m_2, not + m_2 at L_1 = 1). Each regrouped column's coefficients
/// are solved for on their support with the parameters kept as symbols, at states where that
/// small system is regular; K is kept only if it equals the numeric K at the defaults and groups Y
/// exactly at random parameter values too. Small robots only (the symbolic values grow).
void with_geometry_symbols(BaseParameters& out, const Regressor& r, const model::Model& model, const std::vector<ex>& entries,
                           const std::vector<GiNaC::exmap>& states, std::mt19937& rng) {
  if (model.dof() > 4 || model.parameters.empty()) return;
  std::vector<std::size_t> nodes = r.dag.reachable(entries);
  GiNaC::exmap symbols, defaults, moved;
  std::uniform_int_distribution<int> numerator(11, 29);
  for (const model::Parameter& p : model.parameters) {
    bool used = false;
    for (const std::size_t i : nodes) used = used || r.dag.definition(i).has(p.symbol);
    for (const ex& e : entries) used = used || e.has(p.symbol);
    defaults[p.symbol] = rational_of(p.value);
    moved[p.symbol] = used ? ex(numeric(numerator(rng), 10)) : defaults[p.symbol];
    if (used) symbols[p.symbol] = p.symbol;
    else symbols[p.symbol] = defaults[p.symbol];
  }
  bool any = false;
  for (const auto& [symbol, value] : symbols) any = any || value.is_equal(symbol);
  if (!any) return;
  const unsigned nv = r.Y.rows(), P = r.Y.cols();
  ExactEvaluator numeric_values(r.dag, defaults), symbolic_values(r.dag, symbols, true);
  std::vector<std::vector<ex>> at_state(states.size()), symbolic_at_state(states.size());
  for (std::size_t s = 0; s < states.size(); ++s) at_state[s] = numeric_values(entries, states[s]);
  matrix K = out.K;
  std::vector<bool> pivot(P, false);
  for (const int c : out.independent) pivot[static_cast<unsigned>(c)] = true;
  for (unsigned c = 0; c < P; ++c) {
    if (pivot[c]) continue;
    std::vector<unsigned> support;
    for (unsigned k = 0; k < K.rows(); ++k)
      if (!K(k, c).is_zero()) support.push_back(k);
    if (support.empty()) continue;
    // Rows (state, joint) where the support's columns are independent, found on the numbers.
    Echelon chosen;
    std::vector<std::pair<std::size_t, unsigned>> rows;
    for (std::size_t s = 0; s < states.size() && rows.size() < support.size(); ++s)
      for (unsigned i = 0; i < nv && rows.size() < support.size(); ++i) {
        std::vector<numeric> row;
        for (const unsigned k : support)
          row.push_back(GiNaC::ex_to<numeric>(at_state[s][std::size_t{i} * P + static_cast<unsigned>(out.independent[k])]));
        if (chosen.add(row)) rows.emplace_back(s, i);
      }
    if (rows.size() < support.size()) return;
    const auto m = static_cast<unsigned>(support.size());
    matrix A(m, m), b(m, 1), x(m, 1);
    std::vector<GiNaC::symbol> unknowns(m);
    for (unsigned j = 0; j < m; ++j) {
      const auto [s, i] = rows[j];
      if (symbolic_at_state[s].empty()) symbolic_at_state[s] = symbolic_values(entries, states[s]);
      for (unsigned k = 0; k < m; ++k) A(j, k) = symbolic_at_state[s][std::size_t{i} * P + static_cast<unsigned>(out.independent[support[k]])];
      b(j, 0) = symbolic_at_state[s][std::size_t{i} * P + c];
      x(j, 0) = unknowns[j];
    }
    const matrix solution = A.solve(x, b);
    for (unsigned j = 0; j < m; ++j) K(support[j], c) = solution(j, 0).normal();
  }
  // Kept only if it is the numeric K at the defaults and groups Y at other parameter values.
  for (unsigned k = 0; k < K.rows(); ++k)
    for (unsigned c = 0; c < P; ++c)
      if (!(K(k, c).subs(defaults) - out.K(k, c)).normal().is_zero()) return;
  ExactEvaluator elsewhere(r.dag, moved);
  const matrix K_moved = GiNaC::ex_to<matrix>(K.subs(moved));
  for (int s = 0; s < 2; ++s)
    if (!groups_exactly(elsewhere(entries, random_state(r, rng)), out, K_moved, nv, P)) return;
  out.K = K;
  out.geometry_symbols = true;
}

}  // namespace

BaseParameters base_parameters(const Regressor& regressor, const model::Model& model) {
  const DigitsScope digits(60);
  const Regressor& r = regressor;
  const unsigned nv = r.Y.rows(), P = r.Y.cols();
  std::vector<ex> entries;  // row-major
  for (unsigned i = 0; i < nv; ++i)
    for (unsigned c = 0; c < P; ++c) entries.push_back(r.Y(i, c));
  GiNaC::exmap defaults;
  for (const model::Parameter& p : model.parameters) defaults[p.symbol] = rational_of(p.value);
  ExactEvaluator evaluate(r.dag, defaults);
  std::mt19937 rng(20261217);
  BaseParameters out;
  Echelon echelon;
  echelon.tolerance = numeric("1e-30");
  const std::vector<unsigned> order = reduction_order(r);
  // States until the rank has not grown for four in a row (each gives nv rows).
  std::vector<GiNaC::exmap> states;
  for (int quiet = 0; quiet < 4 && echelon.rows.size() < P;) {
    states.push_back(random_state(r, rng));
    const std::vector<ex> values = evaluate(entries, states.back());
    echelon.exact = evaluate.exact();
    bool grew = false;
    for (unsigned i = 0; i < nv; ++i) {
      const std::vector<numeric> row = numeric_row(values, std::size_t{i} * P, P);
      std::vector<numeric> ordered(P);
      for (unsigned c = 0; c < P; ++c) ordered[c] = row[order[c]];
      grew = echelon.add(std::move(ordered)) || grew;
    }
    quiet = grew ? 0 : quiet + 1;
  }
  out.exact = evaluate.exact();
  const auto B = static_cast<unsigned>(echelon.rows.size());
  out.K = matrix(B, P);
  std::vector<bool> used(P, false);
  // The base parameters in Y's column order: row k of the reduction is beta for its pivot.
  std::vector<unsigned> rows(B);
  for (unsigned k = 0; k < B; ++k) rows[k] = k;
  std::sort(rows.begin(), rows.end(), [&](unsigned a, unsigned b) { return order[echelon.pivots[a]] < order[echelon.pivots[b]]; });
  for (unsigned k = 0; k < B; ++k) {
    const std::vector<numeric>& reduced = echelon.rows[rows[k]];
    const unsigned pivot = order[echelon.pivots[rows[k]]];
    out.independent.push_back(static_cast<int>(pivot));
    bool alone = true;
    for (unsigned oc = 0; oc < P; ++oc) {
      const unsigned c = order[oc];
      const numeric& x = reduced[oc];
      if (x.is_zero()) continue;
      used[c] = true;
      alone = alone && c == pivot;
      out.K(k, c) = x;
    }
    out.names.push_back(r.parameters[pivot].name.raw() + (alone ? "" : "R"));
  }
  for (unsigned c = 0; c < P; ++c)
    if (!used[c]) out.unidentifiable.push_back(static_cast<int>(c));

  // The check: Y = Y_b K column by column, at fresh states.
  for (int s = 0; s < 3; ++s) {
    const std::vector<ex> values = evaluate(entries, random_state(r, rng));
    for (unsigned i = 0; i < nv; ++i)
      for (unsigned c = 0; c < P; ++c) {
        ex grouped = 0;
        for (unsigned k = 0; k < B; ++k) grouped += values[std::size_t{i} * P + out.independent[k]] * out.K(k, c);
        const ex difference = values[std::size_t{i} * P + c] - grouped;
        if (!is_zero_value(difference, out.exact, numeric("1e-25")))
          throw ModelError(model.name, fmt::format("base parameters: Y = Y_b K fails at row {}, column {} ({}) by {}", i + 1, c + 1,
                                                   r.parameters[c].name.raw(), GiNaC::ex_to<numeric>(difference).to_double()));
      }
  }
  out.K_numbers = out.K;
  if (out.exact) with_geometry_symbols(out, r, model, entries, states, rng);
  return out;
}

Eigen::MatrixXd numeric_K(const BaseParameters& base, const model::Model& model) {
  const GiNaC::exmap values = model.defaults();
  Eigen::MatrixXd K(base.K_numbers.rows(), base.K_numbers.cols());
  for (unsigned k = 0; k < base.K_numbers.rows(); ++k)
    for (unsigned c = 0; c < base.K_numbers.cols(); ++c) K(k, c) = model::evaluate(base.K_numbers(k, c), values);
  return K;
}

}  // namespace eomgen::symbolic
