// `eomgen print` as text, Unicode or ASCII: the closed form, the structured form and the base
// parameters.
#include <fmt/format.h>

#include <sstream>

#include "emit/escape.hpp"
#include "emit/print_formats.hpp"

namespace eomgen::emit::printing {

using GiNaC::ex;

std::string text_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                           const PrintOptions& options) {
  const Style style = options.ascii ? Style::ascii : Style::unicode;
  const ExpressionPrinter p(model, style, options.digits);
  const VectorNames v = vector_names(model, style);
  const int n = model.dof();
  const std::string tau = style == Style::unicode ? "τ" : "tau";
  std::ostringstream out;
  out << model.name << (model.description.empty() ? "" : ": " + escape::terminal(model.description)) << "\n";
  out << tau << " = M(" << v.q << ") " << v.qdd << " + c(" << v.q << ", " << v.qd << ") + g(" << v.q << ")"
      << (has_friction(ge) ? " + friction" : "") << "\n";
  out << coordinates_and_parameters(model, p);
  auto matrix = [&](const char* title, const char* name, const GiNaC::matrix& m) {
    out << "\n" << title << "\n";
    for (unsigned r = 0; r < m.rows(); ++r)
      for (unsigned k = 0; k < m.cols(); ++k)
        out << "  " << name << index_text(style, {int(r) + 1, int(k) + 1}) << " = " << p.print(m(r, k)) << "\n";
  };
  auto vector = [&](const char* title, const char* name, const GiNaC::matrix& m) {
    out << "\n" << title << "\n";
    for (unsigned r = 0; r < m.rows(); ++r)
      out << "  " << name << index_text(style, {int(r) + 1}) << " = " << p.print(m(r, 0)) << "\n";
  };
  for (Quantity q : options.only) {
    switch (q) {
      case Quantity::M: matrix(("M(" + v.q + "), the mass matrix:").c_str(), "M", ge.M); break;
      case Quantity::c:
        vector(("c(" + v.q + ", " + v.qd + "), the Coriolis and centripetal terms:").c_str(), "c", ge.c);
        break;
      case Quantity::C:
        matrix(("C(" + v.q + ", " + v.qd + "), the Coriolis matrix (c = C " + v.qd + "):").c_str(), "C", ge.C);
        break;
      case Quantity::g: vector(("g(" + v.q + "), the gravity terms:").c_str(), "g", ge.g); break;
      case Quantity::tau:
        out << "\n" << tau << ", the equations of motion:\n";
        for (int r = 0; r < n; ++r)
          out << "  " << tau << index_text(style, {r + 1}) << " = " << ExpressionPrinter::join(tau_terms(ge, eq, r, p))
              << "\n";
        break;
      case Quantity::K: out << "\nK, the kinetic energy:\n  K = " << p.print(ge.K) << "\n"; break;
      case Quantity::P: out << "\nP, the potential energy:\n  P = " << p.print(ge.P) << "\n"; break;
    }
  }
  return out.str();
}

std::string text_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                            const PrintOptions& options, bool friction) {
  const Style style = options.ascii ? Style::ascii : Style::unicode;
  const ExpressionPrinter p(model, style, options.digits);
  const VectorNames v = vector_names(model, style);
  const std::string tau = style == Style::unicode ? "τ" : "tau";
  std::ostringstream out;
  out << model.name << (model.description.empty() ? "" : ": " + escape::terminal(model.description)) << "\n";
  out << tau << " = M(" << v.q << ") " << v.qdd << " + c(" << v.q << ", " << v.qd << ") + g(" << v.q << ")"
      << (friction ? " + friction" : "") << "\n";
  out << coordinates_and_parameters(model, p);
  out << "\nThe structured form: " << r.assignments.size() << " intermediate quantities, each computed once ("
      << r.ops().text() << " in all).\n";
  out << "\nIntermediate quantities:\n";
  for (const auto& a : r.assignments) out << "  " << p.print(a.target) << " = " << p.print(a.value) << "\n";
  for (const StructuredQuantity& sq : qs) {
    const ir::Output& o = *sq.output;
    switch (sq.quantity) {
      case Quantity::M: out << "\nM(" << v.q << "), the mass matrix (symmetric):\n"; break;
      case Quantity::c: out << "\nc(" << v.q << ", " << v.qd << "), the Coriolis and centripetal terms:\n"; break;
      case Quantity::C: out << "\nC(" << v.q << ", " << v.qd << "), the Coriolis matrix (c = C " << v.qd << "):\n"; break;
      case Quantity::g: out << "\ng(" << v.q << "), the gravity terms:\n"; break;
      case Quantity::tau:
        out << "\n" << tau << " = M " << v.qdd << " + c + g, " << (model.floating_base ? "Newton-Euler" : "Lagrange's equations")
            << ":\n";
        break;
      case Quantity::K: out << "\nK, the kinetic energy:\n"; break;
      case Quantity::P: out << "\nP, the potential energy:\n"; break;
    }
    const std::string name = sq.quantity == Quantity::tau ? tau : quantity_name(sq.quantity);
    for (unsigned i = 0; i < o.rows; ++i)
      for (unsigned k = o.symmetric ? i : 0; k < o.cols; ++k) {
        const std::string index = sq.scalar()   ? ""
                                  : sq.matrix() ? index_text(style, {int(i) + 1, int(k) + 1})
                                                : index_text(style, {int(i) + 1});
        out << "  " << name << index << " = " << p.print(o.at(i, k)) << "\n";
      }
  }
  return out.str();
}

std::string text_base_parameters(const BaseParameterList& list, bool ascii) {
  std::ostringstream out;
  out << list.summary << "\n";
  const std::string beta = ascii ? "beta" : "β";
  for (std::size_t k = 0; k < list.names.size(); ++k) {
    const std::string index = ascii ? std::to_string(k + 1) : unicode_name("", std::to_string(k + 1), 0);
    out << fmt::format("{}{} {} = {}\n", beta, index, escape::terminal(list.names[k]), ExpressionPrinter::join(list.terms[k]));
  }
  out << "unidentifiable: " << list.unidentifiable_text(escape::terminal) << "\n";
  return out.str();
}

}  // namespace eomgen::emit::printing
