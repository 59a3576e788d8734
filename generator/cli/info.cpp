#include "info.hpp"
#include "emit/escape.hpp"
#include "model/to_runtime.hpp"

#include <sstream>

#include <fmt/format.h>

namespace eomgen::cli {

namespace {
std::string vec(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{:.6g}", i ? ", " : "", v[i] == 0 ? 0.0 : v[i]);
  return s + "]";
}
std::string mat(const Eigen::MatrixXd& m, const std::string& indent) {
  std::string s;
  for (Eigen::Index r = 0; r < m.rows(); ++r) s += indent + vec(m.row(r).transpose()) + "\n";
  return s;
}
std::string expr(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}
}  // namespace

std::string info_text(const model::Model& m) {
  const GiNaC::exmap values = m.defaults();
  std::string out;
  out += fmt::format("robot {} ({}): {} joints{}{}{}\n", m.name, emit::escape::terminal(m.source), m.dof(), m.is_chain() ? "" : " in a tree",
                     m.coupled() ? fmt::format(", {} of them independent", m.coordinates()) : "",
                     m.floating_base ? fmt::format(" on a floating base (nq = {}, nv = {})", m.nq(), m.nv()) : "");
  if (!m.description.empty()) out += "  " + emit::escape::terminal(m.description) + "\n";
  if (!m.format.empty()) out += "format: " + m.format + "\n";
  if (!m.parameters.empty()) {
    out += "parameters:\n";
    for (const auto& p : m.parameters)
      out += fmt::format("  {} = {:.6g}{}{}\n", p.name, p.value, p.unit.empty() ? "" : " " + emit::escape::terminal(p.unit),
                         p.description.empty() ? "" : "  (" + emit::escape::terminal(p.description) + ")");
  }
  out += "gravity in {0}: " + vec(model::evaluate_vec3(m.gravity, values)) + "\n";
  double total = 0;
  if (m.floating_base) {
    const double mass = model::evaluate(m.base.mass, values);
    total += mass;
    out += fmt::format("floating base {{b}}: mass {:.6g} kg, centre of mass {} m\n", mass, vec(model::evaluate_vec3(m.base.com, values)));
    out += "  inertia about the centre of mass (kg m^2):\n" + mat(model::evaluate_mat3(m.base.inertia, values), "    ");
  }
  out += "joints (frame {j_i} of joint i, bodies in {j_i}):\n";
  for (int i = 0; i < m.dof(); ++i) {
    const model::Joint& j = m.joints[i];
    const double mass = model::evaluate(j.link.mass, values);
    total += mass;
    const std::string on = m.is_chain() ? "" : j.parent < 0 ? ", on the base" : ", on joint " + std::to_string(j.parent + 1);
    out += fmt::format("  {} {}: {} ({}), coordinate {}, moves link {}{}\n", i + 1, emit::escape::terminal(j.name), model::traits(j.type).name,
                       model::traits(j.type).unit, j.q.get_name(), emit::escape::terminal(j.link_name), on);
    if (j.mimic)
      out += fmt::format("      coupled: {} = {} (joint {}'s coordinate, no degree of freedom of its own)\n", j.q.get_name(),
                         model::affine_text(model::evaluate(j.mimic->multiplier, values),
                                            m.joints[static_cast<std::size_t>(j.mimic->source)].q.get_name(),
                                            model::evaluate(j.mimic->offset, values)),
                         j.mimic->source + 1);
    const std::string symbolic = GiNaC::is_a<GiNaC::numeric>(j.link.mass) ? "" : " = " + expr(j.link.mass);
    out += fmt::format("      mass{} = {:.6g} kg, centre of mass {} m{}\n", symbolic, mass,
                       vec(model::evaluate_vec3(j.link.com, values)),
                       j.inertial_given ? "" : " (no inertial in the description: massless)");
    out += "      inertia about the centre of mass (kg m^2):\n" + mat(model::evaluate_mat3(j.link.inertia, values), "        ");
    for (const model::Body& b : j.attached) {  // a payload (--param payload.*)
      const double payload = model::evaluate(b.mass, values);
      total += payload;
      out += fmt::format("      payload: mass = {} = {:.6g} kg, centre of mass {} m\n", expr(b.mass), payload,
                         vec(model::evaluate_vec3(b.com, values)));
      out += "        inertia about its centre of mass (kg m^2):\n" + mat(model::evaluate_mat3(b.inertia, values), "          ");
    }
    if (!j.viscous.is_zero() || !j.coulomb.is_zero())
      out += fmt::format("      friction: viscous {:.6g}, Coulomb {:.6g}\n", model::evaluate(j.viscous, values),
                         model::evaluate(j.coulomb, values));
    if (!j.armature.is_zero()) out += fmt::format("      armature {:.6g}\n", model::evaluate(j.armature, values));
    if (j.limits.lower || j.limits.upper)
      out += fmt::format("      limits [{:.6g}, {:.6g}]\n", j.limits.lower ? model::evaluate(*j.limits.lower, values) : -INFINITY,
                         j.limits.upper ? model::evaluate(*j.limits.upper, values) : INFINITY);
  }
  out += fmt::format("total mass {:.6g} kg\n", total);
  out += "tip frames:";
  for (const model::Frame& t : m.tips)
    out += fmt::format(" {} (on {})", t.name.empty() ? std::string("tip") : emit::escape::terminal(t.name), emit::escape::terminal(m.link_name(t.link)));
  out += "\n";

  const eomgen::Model<double> rt = model::to_runtime(m, values);
  out += "numeric model in the notes' terms (link frames {i} at the centres of mass):\n";
  for (int i = 0; i < rt.joints(); ++i) {
    out += fmt::format("  M_{{{},{}}} =\n", i + 1, rt.parent[static_cast<std::size_t>(i)] + 1) + mat(rt.M[i].matrix(), "    ");
    out += fmt::format("  A_{} = {}\n", i + 1, vec(rt.A[i]));
    out += fmt::format("  G_{} =\n", i + 1) + mat(rt.G[i].matrix(), "    ");
  }
  for (const Tip<double>& t : rt.tips)
    out += fmt::format("  M_{{{},{}}} =\n", t.name, t.body + 1) + mat(t.M.matrix(), "    ");
  return out;
}

}  // namespace eomgen::cli
