// What emit/print.cpp shares with its formats: print_text.cpp (Unicode and ASCII text),
// print_latex.cpp (LaTeX and Markdown) and print_json.cpp. print.cpp derives and groups the
// equations and builds the structured form's routine; each format file writes them, the closed
// form, the structured form and the base parameters alike.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "emit/expression_printer.hpp"
#include "emit/print.hpp"
#include "ir/routine.hpp"

namespace eomgen::emit::printing {

const char* quantity_name(Quantity q);

/// Unicode subscript of a 1-based index (joint numbers stay below 10 in the closed form).
std::string index_text(Style style, std::initializer_list<int> indices);

/// The names of the coordinate vector and its derivatives: theta, q... when every joint shares
/// one base name, q otherwise.
struct VectorNames {
  std::string q, qd, qdd;
};
VectorNames vector_names(const model::Model& model, Style style);

/// The terms of tau_r as the notes write them, in groups: M_r1 qdd_1 + ... | c_r | g_r | friction_r.
std::vector<std::vector<SignedTerm>> tau_groups(const GroupedEquations& ge, const symbolic::Equations& eq, int r,
                                                const ExpressionPrinter& p);
std::vector<SignedTerm> tau_terms(const GroupedEquations& ge, const symbolic::Equations& eq, int r,
                                  const ExpressionPrinter& p);
bool has_friction(const GroupedEquations& ge);

/// One printed quantity of the structured form: its entries over the routine's intermediates.
struct StructuredQuantity {
  Quantity quantity;
  const ir::Output* output;
  bool scalar() const { return quantity == Quantity::K || quantity == Quantity::P; }
  bool matrix() const { return quantity == Quantity::M || quantity == Quantity::C; }
};

/// The base parameters as every format lists them.
struct BaseParameterList {
  std::string model_name;
  std::string summary;  // "NAME: B base parameters of P standard parameters (...)"
  std::size_t standard = 0;
  bool exact = true;
  std::vector<model::Text> names;                // from the description's link and joint names
  std::vector<std::vector<SignedTerm>> terms;  // beta_k's, in the format's style
  std::vector<model::Text> unidentifiable;
  /// The unidentifiable ones as the text formats list them, each escaped by `escape`: "m1, fv1",
  /// or "none".
  template <class Escape>
  std::string unidentifiable_text(Escape escape) const {
    std::string out;
    for (std::size_t k = 0; k < unidentifiable.size(); ++k) out += (k ? ", " : "") + escape(unidentifiable[k]);
    return out.empty() ? "none" : out;
  }
};

// The closed form.
std::string text_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                           const PrintOptions& options);
std::string latex_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                            const PrintOptions& options);
std::string markdown_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                               const PrintOptions& options);
std::string json_equations(const model::Model& model, const symbolic::Equations& eq, const GroupedEquations& ge,
                           const PrintOptions& options);

// The structured form.
std::string text_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                            const PrintOptions& options, bool friction);
std::string latex_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                             const PrintOptions& options);
std::string markdown_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs,
                                const PrintOptions& options);
std::string json_structured(const model::Model& model, const ir::Routine& r, const std::vector<StructuredQuantity>& qs);

// The base parameters.
std::string text_base_parameters(const BaseParameterList& list, bool ascii);
std::string latex_base_parameters(const BaseParameterList& list);
std::string markdown_base_parameters(const BaseParameterList& list);
std::string json_base_parameters(const BaseParameterList& list);

}  // namespace eomgen::emit::printing
