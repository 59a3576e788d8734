// `eomgen print --format json`: the closed form, the structured form and the base parameters
// for programs, each expression in GiNaC's syntax (docs/print-formats.md).
#include <cmath>
#include <sstream>

#include "emit/code_printer.hpp"
#include "emit/escape.hpp"
#include "emit/json.hpp"
#include "emit/print_formats.hpp"

namespace eomgen::emit::printing {

using GiNaC::ex;

namespace {

/// The JSON's opening members: name, (description,) (form,) coordinates, velocities, accelerations, parameters.
std::string json_opening(const model::Model& model, const std::string& form) {
  const auto names = [&](int dots) {
    std::string s = "[";
    // The independent joints': a coupled joint's coordinate is its source's.
    for (int k = 0; k < model.coordinates(); ++k) {
      const auto& j = model.joints[static_cast<std::size_t>(model.independent_joint(k))];
      s += (k ? ", " : "") + escape::json_string((dots == 0 ? j.q : dots == 1 ? j.qd : j.qdd).get_name());
    }
    return s + "]";
  };
  std::string out = "{\n  \"name\": " + escape::json_string(model.name) + ",\n";
  if (!model.description.empty()) out += "  \"description\": " + escape::json_string(model.description) + ",\n";
  if (!form.empty()) out += "  \"form\": " + escape::json_string(form) + ",\n";
  out += "  \"coordinates\": " + names(0) + ",\n  \"velocities\": " + names(1) + ",\n  \"accelerations\": " + names(2) +
         ",\n  \"parameters\": {";
  for (size_t i = 0; i < model.parameters.size(); ++i) {
    const model::Parameter& p = model.parameters[i];
    if (!std::isfinite(p.value))
      throw EmitError("print: parameters." + p.name, "the default " + model::shortest_decimal(p.value) + " is not finite");
    out += (i ? ", " : "") + escape::json_string(p.name) + ": " + model::shortest_decimal(p.value);
  }
  return out + "}";
}


}  // namespace

std::string json_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                           const PrintOptions& options) {
  const ExpressionPrinter p(model, Style::ginac);
  const int n = model.dof();
  std::ostringstream out;
  // An entry's text; an EmitError naming it ("print: M[0][1]") if it holds inf or nan.
  const auto entry = [&](const ex& e, const std::string& what) {
    require_finite(e, "print: " + what);
    return escape::json_string(p.print(e));
  };
  auto column = [&](const GiNaC::matrix& m, const std::string& name) {
    std::string s = "[";
    for (unsigned r = 0; r < m.rows(); ++r)
      s += std::string(r ? ",\n    " : "\n    ") + entry(m(r, 0), name + "[" + std::to_string(r) + "]");
    return s + "\n  ]";
  };
  auto rows = [&](const GiNaC::matrix& m, const std::string& name) {
    std::string s = "[";
    for (unsigned r = 0; r < m.rows(); ++r) {
      s += r ? ",\n    [" : "\n    [";
      for (unsigned k = 0; k < m.cols(); ++k)
        s += (k ? ", " : "") + entry(m(r, k), name + "[" + std::to_string(r) + "][" + std::to_string(k) + "]");
      s += "]";
    }
    return s + "\n  ]";
  };
  out << json_opening(model, "");
  for (Quantity q : options.only) {
    out << ",\n  " << escape::json_string(quantity_name(q)) << ": ";
    switch (q) {
      case Quantity::M: out << rows(ge.M, "M"); break;
      case Quantity::c: out << column(ge.c, "c"); break;
      case Quantity::C: out << rows(ge.C, "C"); break;
      case Quantity::g: out << column(ge.g, "g"); break;
      case Quantity::tau: {
        out << "[";
        for (int r = 0; r < n; ++r) {
          require_finite(eq.tau(static_cast<unsigned>(r), 0), "print: tau[" + std::to_string(r) + "]");
          out << (r ? ",\n    " : "\n    ") << escape::json_string(ExpressionPrinter::join(tau_terms(ge, eq, r, p)));
        }
        out << "\n  ],\n  \"friction\": " << column(ge.friction, "friction");
        break;
      }
      case Quantity::K: out << entry(ge.K, "K"); break;
      case Quantity::P: out << entry(ge.P, "P"); break;
    }
  }
  out << "\n}\n";
  return out.str();
}

std::string json_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs) {
  const ExpressionPrinter p(model, Style::ginac);
  std::ostringstream out;
  // An entry's text; an EmitError naming it ("print: M[0][1]") if it holds inf or nan.
  const auto entry = [&](const ex& e, const std::string& what) {
    require_finite(e, "print: " + what);
    return escape::json_string(p.print(e));
  };
  out << json_opening(model, "structured") << ",\n  \"intermediates\": [";
  for (std::size_t k = 0; k < r.assignments.size(); ++k) {
    const std::string target = r.assignments[k].target.get_name();
    out << (k ? ",\n    [" : "\n    [") << escape::json_string(target) << ", " << entry(r.assignments[k].value, target) << "]";
  }
  out << "\n  ]";
  for (const StructuredQuantity& sq : qs) {
    const ir::Output& o = *sq.output;
    const std::string name = quantity_name(sq.quantity);
    out << ",\n  " << escape::json_string(name) << ": ";
    if (sq.scalar()) {
      out << entry(o.at(0, 0), name);
      continue;
    }
    out << "[";
    for (unsigned i = 0; i < o.rows; ++i) {
      out << (i ? ",\n    " : "\n    ");
      const std::string row = name + "[" + std::to_string(i) + "]";
      if (!sq.matrix()) {
        out << entry(o.at(i, 0), row);
        continue;
      }
      out << "[";
      for (unsigned k = 0; k < o.cols; ++k)
        out << (k ? ", " : "") << entry(o.symmetric && k < i ? o.at(k, i) : o.at(i, k), row + "[" + std::to_string(k) + "]");
      out << "]";
    }
    out << "\n  ]";
  }
  out << "\n}\n";
  return out.str();
}

std::string json_base_parameters(const BaseParameterList& list) {
  std::ostringstream out;
  out << "{\n  \"name\": " << escape::json_string(list.model_name) << ",\n  \"standard_parameters\": " << list.standard
      << ",\n  \"count\": " << list.names.size() << ",\n  \"exact\": " << (list.exact ? "true" : "false")
      << ",\n  \"base_parameters\": [";
  for (std::size_t k = 0; k < list.names.size(); ++k)
    out << (k ? ",\n    " : "\n    ") << "{\"name\": " << escape::json_string(list.names[k])
        << ", \"expression\": " << escape::json_string(ExpressionPrinter::join(list.terms[k])) << "}";
  out << "\n  ],\n  \"unidentifiable\": [";
  for (std::size_t k = 0; k < list.unidentifiable.size(); ++k) out << (k ? ", " : "") << escape::json_string(list.unidentifiable[k]);
  out << "]\n}\n";
  return out.str();
}

}  // namespace eomgen::emit::printing
