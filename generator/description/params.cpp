#include "description/params.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <set>
#include <vector>

#include "description/inertia.hpp"
#include "description/names.hpp"
#include "description/tree.hpp"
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

namespace {

/// A payload's body at a tip frame: `payload.*` at tips[0], `payload@FRAME.*` at the frame so named.
struct Payload {
  int frame = 0;
  std::string what;     // "payload" or "payload@FRAME", as named
  std::string id;       // the prefix of its parameters' names
  model::Body body;
};

/// name(item) for each of `items`, as description::listed puts them: "a, b, c".
template <class Items, class Name> std::string names_listed(const Items& items, Name name) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(name(item));
  return description::listed(names);
}
std::string tip_frames(const model::Model& m) {
  return names_listed(m.tips, [](const model::Frame& t) { return t.name.raw(); });
}

/// The tip frame a `payload@FRAME` names (0 for `payload`), or an error listing the frames.
int payload_frame(const model::Model& m, const std::string& owner) {
  if (owner == "payload") return 0;
  const std::string frame = owner.substr(std::string("payload@").size());
  for (std::size_t k = 0; k < m.tips.size(); ++k)
    if (m.tips[k].name.raw() == frame) return static_cast<int>(k);
  throw DescriptionError({m.source.raw()}, "--param",
                         fmt::format("'{}': no tip frame is named '{}'; the tip frames are {}", owner, frame, tip_frames(m)));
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
  std::vector<Payload> payloads;        // in the order first named
  const auto is_body_field = [](const std::string& field) { return field == "mass" || field == "com" || field == "inertia"; };
  /// `body`'s mass, centre of mass or inertia as parameters named `id`_mass, `id`_com_x, `id`_ixx, ...,
  /// described as what[0], what[1] and what[2] say.
  const auto parameterize = [&](const std::string& name, const std::string& field, model::Body& body, const std::string& id,
                                const std::string& latex, const std::array<std::string, 3>& what) {
    if (field == "mass") body.mass = params.add(name, id + "_mass", "m_{" + latex + "}", body.mass, "kg", what[0]);
    if (field == "com") body.com = params.add_vec3(name, id + "_com", "c_{" + latex + ",", body.com, "m", what[1]);
    if (field == "inertia") body.inertia = params.add_inertia(name, id + "_i", "I_{" + latex + ",", body.inertia, what[2]);
  };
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
    const auto joint = std::find_if(m.joints.begin(), m.joints.end(), [&](const model::Joint& j) { return j.link_name == owner; });
    const bool is_payload = owner == "payload" || owner.rfind("payload@", 0) == 0;
    const bool floating_body = m.floating_base && (owner == "base" || (!m.base_name.empty() && owner == m.base_name.raw()));
    if (name == "gravity") {
      m.gravity = params.add_vec3(name, "gravity", "g_{", m.gravity, "m/s^2", "gravity in {0}");
    } else if (is_payload && is_body_field(field)) {
      const int frame = payload_frame(m, owner);
      const model::Frame& tip = m.tips[static_cast<std::size_t>(frame)];
      const std::string tip_name = tip.name.empty() ? "the tip frame" : "tip frame " + tip.name.raw();
      if (tip.link < 0)
        throw DescriptionError({m.source.raw()}, "--param",
                               m.floating_base
                                   ? fmt::format("{}: {} is fixed in the floating base; name base.mass, base.com and base.inertia "
                                                 "for what the base carries",
                                                 name, tip_name)
                                   : fmt::format("{}: {} is fixed in the base, where a payload moves nothing", name, tip_name));
      auto payload = std::find_if(payloads.begin(), payloads.end(), [&](const Payload& p) { return p.frame == frame; });
      if (payload != payloads.end() && payload->what != owner)
        throw DescriptionError({m.source.raw()}, "--param",
                               fmt::format("'{}': {} and {} name the same tip frame", name, payload->what, owner));
      if (payload == payloads.end()) {
        Payload fresh;
        fresh.frame = frame;
        fresh.what = owner;
        fresh.id = owner == "payload" ? "payload" : identifier_from("payload_" + tip.name.raw(), "payload");
        payloads.push_back(fresh);
        payload = payloads.end() - 1;
      }
      const std::string link = m.link_name(tip.link).raw();
      const std::string in = tip_name + (tip.name.raw() == link ? "" : " on link " + link);
      const std::string latex = owner == "payload" ? "\\mathrm{payload}" : latex_text("payload@" + tip.name.raw());
      parameterize(name, field, payload->body, payload->id, latex,
                   {"the payload's mass, in " + in, "the payload's centre of mass, in " + in,
                    "the payload's inertia about its centre of mass, in " + in});
    } else if (floating_body && is_body_field(field)) {
      parameterize(name, field, m.base, "base", "\\mathrm{base}",
                   {"the mass of the floating base", "the centre of mass of the floating base, in its frame {b}",
                    "the inertia of the floating base about its centre of mass"});
    } else if (joint != m.joints.end() && is_body_field(field)) {
      parameterize(name, field, joint->link, identifier_from(owner, "link"), latex_text(owner),
                   {"the mass of " + owner, "the centre of mass of " + owner + ", in its joint frame",
                    "the inertia of " + owner + " about its centre of mass"});
    } else {
      const std::string known = names_listed(m.parameters, [](const model::Parameter& p) { return p.name; });
      const std::string links = names_listed(m.joints, [](const model::Joint& j) { return j.link_name.raw(); });
      std::string what;
      if (joint != m.joints.end() || floating_body || is_payload)
        what = fmt::format("'{}': a body's quantity is mass, com or inertia, found '{}'", name, field);
      else if (owner == "base" && !m.floating_base)
        what = fmt::format("'{}': the base is fixed (no --floating-base), so its body moves nothing", name);
      else
        what = fmt::format("'{}' is none of {}payload.mass, payload.com, payload.inertia (at tip frame {}), payload@FRAME.mass, "
                           "payload@FRAME.com, payload@FRAME.inertia with FRAME a tip frame ({}), gravity, {}or LINK.mass, "
                           "LINK.com, LINK.inertia with LINK a moving link ({})",
                           name, known.empty() ? "" : "the description's parameters (" + known + "), ", m.tip().name.raw(), tip_frames(m),
                           m.floating_base ? "base.mass, base.com, base.inertia (the floating base), " : "", links);
      throw DescriptionError({m.source.raw()}, "--param", what);
    }
    order.insert(order.end(), params.added().begin() + static_cast<std::ptrdiff_t>(added_before), params.added().end());
  }
  for (const Payload& payload : payloads) {
    if (payload.body.mass.is_zero())
      throw DescriptionError({m.source.raw()}, "--param",
                             fmt::format("{0}.com and {0}.inertia need {0}.mass too: the payload's mass is otherwise 0", payload.what));
    const model::Frame& tip = m.tips[static_cast<std::size_t>(payload.frame)];
    m.joints[static_cast<std::size_t>(tip.link)].attached.push_back(transform_body(payload.body, tip.pose));
  }
  // The description's parameters not named: folded to their values.
  GiNaC::exmap folded;
  for (const model::Parameter& p : m.parameters)
    if (!yaml_kept.count(p.name)) folded[p.symbol] = model::decimal(p.value);
  substitute(m, folded);
  m.parameters = order;
}

}  // namespace eomgen::description
