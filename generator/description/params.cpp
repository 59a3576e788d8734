#include "description/params.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <vector>

#include "description/inertia.hpp"
#include "description/names.hpp"
#include "description/yaml_description.hpp"
#include "error.hpp"

namespace eomgen::description {

namespace {

using GiNaC::ex;

constexpr const char* axes[3] = {"x", "y", "z"};
// An inertia's six entries, URDF's names, and where each sits in the matrix.
struct InertiaEntry {
  const char* name;
  unsigned r, k;
};
constexpr InertiaEntry inertia_entries[6] = {{"xx", 0, 0}, {"xy", 0, 1}, {"xz", 0, 2}, {"yy", 1, 1}, {"yz", 1, 2}, {"zz", 2, 2}};

ex substituted(const ex& e, const GiNaC::exmap& values) { return e.subs(values); }
GiNaC::matrix substituted(const GiNaC::matrix& m, const GiNaC::exmap& values) {
  return GiNaC::ex_to<GiNaC::matrix>(m.subs(values));
}
void substitute(model::Body& b, const GiNaC::exmap& values) {
  b.mass = substituted(b.mass, values);
  b.com = substituted(b.com, values);
  b.inertia = substituted(b.inertia, values);
}

/// Every expression of the model with `values` substituted.
void substitute(model::Model& m, const GiNaC::exmap& values) {
  for (model::Joint& j : m.joints) {
    j.origin = {substituted(j.origin.R, values), substituted(j.origin.p, values)};
    j.screw = substituted(j.screw, values);
    j.viscous = substituted(j.viscous, values);
    j.coulomb = substituted(j.coulomb, values);
    j.armature = substituted(j.armature, values);
    for (std::optional<ex>* limit : {&j.limits.lower, &j.limits.upper, &j.limits.velocity, &j.limits.effort})
      if (*limit) **limit = substituted(**limit, values);
    substitute(j.link, values);
    for (model::Body& b : j.attached) substitute(b, values);
  }
  for (model::Frame& t : m.tips) t.pose = {substituted(t.pose.R, values), substituted(t.pose.p, values)};
  m.gravity = substituted(m.gravity, values);
  substitute(m.base, values);
}

/// `text` for LaTeX's \mathrm: underscores escaped.
std::string latex_text(const std::string& text) {
  std::string out;
  for (const char ch : text) out += ch == '_' ? std::string("\\_") : std::string(1, ch);
  return "\\mathrm{" + out + "}";
}

class Parameterizer {
 public:
  explicit Parameterizer(model::Model& m) : m_(m) {
    for (const model::Parameter& p : m.parameters) taken_.insert(p.name);
  }

  /// A new parameter of the model: its symbol, with `value` as its default.
  ex add(const std::string& what, const std::string& name, const std::string& latex, const ex& value, const std::string& unit,
         const std::string& description) {
    if (taken_.count(name))
      throw DescriptionError({m_.source.raw()}, "--param", fmt::format("{}: its parameter name '{}' is already taken", what, name));
    if (const auto problem = identifier_problem(name, IdentifierUse::member))
      throw DescriptionError({m_.source.raw()}, "--param", fmt::format("{}: its parameter name: {}", what, *problem));
    taken_.insert(name);
    model::Parameter p;
    p.name = name;
    p.symbol = GiNaC::symbol(name, latex);
    p.latex = latex;
    try {
      p.value = model::evaluate(value, defaults_);
    } catch (const std::domain_error& e) {
      throw DescriptionError({m_.source.raw()}, "--param", what + ": " + e.what());
    }
    p.unit = unit;
    p.description = description;
    p.where = {m_.source.raw()};
    added_.push_back(p);
    return p.symbol;
  }
  model::Vec3 add_vec3(const std::string& what, const std::string& name, const std::string& latex, const model::Vec3& value,
                       const std::string& unit, const std::string& description) {
    model::Vec3 out(3, 1);
    for (unsigned a = 0; a < 3; ++a)
      out(a, 0) = add(what, name + "_" + axes[a], latex + axes[a] + "}", value(a, 0), unit, fmt::format("{}, {}", description, axes[a]));
    return out;
  }
  model::Mat3 add_inertia(const std::string& what, const std::string& name, const std::string& latex, const model::Mat3& value,
                          const std::string& description) {
    model::Mat3 out(3, 3);
    for (const InertiaEntry& e : inertia_entries) {
      const ex s = add(what, name + e.name, latex + e.name + "}", value(e.r, e.k), "kg m^2", fmt::format("{}, {}", description, e.name));
      out(e.r, e.k) = s;
      out(e.k, e.r) = s;
    }
    return out;
  }

  std::vector<model::Parameter>& added() { return added_; }

 private:
  model::Model& m_;
  const GiNaC::exmap defaults_ = m_.defaults();
  std::set<std::string> taken_;
  std::vector<model::Parameter> added_;
};

std::vector<std::string> split(const std::string& spec) {
  std::vector<std::string> out;
  std::string item;
  for (const char ch : spec + ",") {
    if (ch != ',') {
      if (!std::isspace(static_cast<unsigned char>(ch))) item += ch;
      continue;
    }
    out.push_back(item);
    item.clear();
  }
  return out;
}

}  // namespace

void apply_params(model::Model& m, const std::string& spec) {
  const std::vector<std::string> names = split(spec);
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (name.empty()) throw DescriptionError({m.source.raw()}, "--param", fmt::format("an empty name in '{}'", spec));
    if (!seen.insert(name).second) throw DescriptionError({m.source.raw()}, "--param", "'" + name + "' is named twice");
  }
  std::set<std::string> yaml_kept;
  Parameterizer params(m);
  std::vector<model::Parameter> order;  // Params' fields, in the order named
  const model::Frame& tip = m.tip();
  const std::string tip_name = tip.name.empty() ? "the tip frame" : "tip frame " + tip.name.raw();
  model::Body payload;
  bool has_payload = false;
  for (const std::string& name : names) {
    if (const model::Parameter* p = m.parameter(name)) {
      yaml_kept.insert(name);
      order.push_back(*p);
      continue;
    }
    const std::size_t added_before = params.added().size();
    const auto dot = name.find('.');
    const std::string owner = dot == std::string::npos ? name : name.substr(0, dot);
    const std::string field = dot == std::string::npos ? "" : name.substr(dot + 1);
    if (name == "gravity") {
      m.gravity = params.add_vec3(name, "gravity", "g_{", m.gravity, "m/s^2", "gravity in {0}");
    } else if (owner == "payload" && (field == "mass" || field == "com" || field == "inertia")) {
      if (tip.link < 0)
        throw DescriptionError({m.source.raw()}, "--param", fmt::format("{}: {} is fixed in the base, where a payload moves nothing", name, tip_name));
      has_payload = true;
      const std::string link = m.link_name(tip.link).raw();
      const std::string on = "the payload's {}, in " + tip_name + (tip.name.raw() == link ? "" : " on link " + link);
      if (field == "mass") payload.mass = params.add(name, "payload_mass", "m_{\\mathrm{payload}}", 0, "kg", fmt::format(fmt::runtime(on), "mass"));
      if (field == "com")
        payload.com = params.add_vec3(name, "payload_com", "c_{\\mathrm{payload},", model::vec3(0, 0, 0), "m", fmt::format(fmt::runtime(on), "centre of mass"));
      if (field == "inertia")
        payload.inertia = params.add_inertia(name, "payload_i", "I_{\\mathrm{payload},", model::zero3(),
                                             fmt::format(fmt::runtime(on), "inertia about its centre of mass"));
    } else {
      const auto joint = std::find_if(m.joints.begin(), m.joints.end(), [&](const model::Joint& j) { return j.link_name == owner; });
      if (joint == m.joints.end() || !(field == "mass" || field == "com" || field == "inertia")) {
        std::string known;
        for (const model::Parameter& p : m.parameters) known += (known.empty() ? "" : ", ") + p.name;
        std::string links;
        for (const model::Joint& j : m.joints) links += (links.empty() ? "" : ", ") + j.link_name.raw();
        const std::string what =
            joint != m.joints.end()
                ? fmt::format("'{}': a link's quantity is mass, com or inertia, found '{}'", name, field)
                : fmt::format("'{}' is none of {}payload.mass, payload.com, payload.inertia, gravity or LINK.mass, LINK.com, "
                              "LINK.inertia with LINK a moving link ({})",
                              name, known.empty() ? "" : "the description's parameters (" + known + "), ", links);
        throw DescriptionError({m.source.raw()}, "--param", what);
      }
      model::Body& body = joint->link;
      const std::string id = identifier_from(owner, "link"), latex = latex_text(owner);
      if (field == "mass") body.mass = params.add(name, id + "_mass", "m_{" + latex + "}", body.mass, "kg", "the mass of " + owner);
      if (field == "com")
        body.com = params.add_vec3(name, id + "_com", "c_{" + latex + ",", body.com, "m", "the centre of mass of " + owner + ", in its joint frame");
      if (field == "inertia")
        body.inertia = params.add_inertia(name, id + "_i", "I_{" + latex + ",", body.inertia, "the inertia of " + owner + " about its centre of mass");
    }
    order.insert(order.end(), params.added().begin() + static_cast<std::ptrdiff_t>(added_before), params.added().end());
  }
  if (has_payload) {
    if (payload.mass.is_zero())
      throw DescriptionError({m.source.raw()}, "--param",
                             "payload.com and payload.inertia need payload.mass too: the payload's mass is otherwise 0");
    m.joints[static_cast<std::size_t>(tip.link)].attached.push_back(transform_body(payload, tip.pose));
  }
  // The description's parameters not named: folded to their values.
  GiNaC::exmap folded;
  for (const model::Parameter& p : m.parameters)
    if (!yaml_kept.count(p.name)) folded[p.symbol] = model::decimal(p.value);
  substitute(m, folded);
  m.parameters = order;
}

}  // namespace eomgen::description
