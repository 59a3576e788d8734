// `eomgen check`: the answers read (every problem of them at its line and column, before any
// derivation), each compared with the closed form in the trigonometric normal form, and the
// report: equal, or the difference, its terms and a state where the two differ.
#include "emit/check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <sstream>

#include "description/checks.hpp"
#include "description/expression.hpp"
#include "description/input_file.hpp"
#include "description/names.hpp"
#include "emit/escape.hpp"
#include "emit/expression_printer.hpp"
#include "emit/grouping.hpp"
#include "emit/print_formats.hpp"
#include "error.hpp"
#include "symbolic/closed_form.hpp"
#include "symbolic/trig.hpp"

namespace eomgen::emit {

using GiNaC::ex;

namespace {

enum class Kind { M, C, c, g, tau, K, P };

/// The quantity an answer names, its row and column 0-based.
struct Entry {
  Kind kind = Kind::K;
  int row = 0, col = 0;
  bool operator<(const Entry& o) const { return std::tie(kind, row, col) < std::tie(o.kind, o.row, o.col); }
};

struct Answer {
  std::string name;  // as written
  Entry entry;
  ex value;
  model::Location where;  // the name's
};

std::string join(const std::vector<std::string>& words, const std::string& last = ", ") {
  std::string out;
  for (std::size_t k = 0; k < words.size(); ++k)
    out += (k == 0 ? "" : k + 1 == words.size() ? last : ", ") + words[k];
  return out;
}

/// A 1-based index written in digits, at most 4 of them; 0 for anything else.
int index_of(const std::string& digits) {
  if (digits.empty() || digits.size() > 4 || digits[0] == '0') return 0;
  for (char ch : digits)
    if (!std::isdigit(static_cast<unsigned char>(ch))) return 0;
  return std::stoi(digits);
}

/// The entry `name` denotes for a robot of n joints, or nothing. M12 and M1_2 are the same; above
/// nine joints only the second (M110 could be row 1, column 10 or row 11, column 0).
std::optional<Entry> entry_of(const std::string& name, int n) {
  if (name == "K") return Entry{Kind::K, 0, 0};
  if (name == "P") return Entry{Kind::P, 0, 0};
  if (name.size() >= 2 && (name[0] == 'M' || name[0] == 'C')) {
    const Kind kind = name[0] == 'M' ? Kind::M : Kind::C;
    const std::string rest = name.substr(1);
    int r = 0, k = 0;
    if (const auto underscore = rest.find('_'); underscore != std::string::npos) {
      r = index_of(rest.substr(0, underscore));
      k = index_of(rest.substr(underscore + 1));
    } else if (rest.size() == 2 && n <= 9) {
      r = index_of(rest.substr(0, 1));
      k = index_of(rest.substr(1));
    }
    if (r < 1 || k < 1 || r > n || k > n) return std::nullopt;
    return Entry{kind, r - 1, k - 1};
  }
  for (const auto& [prefix, kind] : {std::pair{"tau", Kind::tau}, std::pair{"c", Kind::c}, std::pair{"g", Kind::g}}) {
    const std::string p = prefix;
    if (name.compare(0, p.size(), p) != 0) continue;
    const int r = index_of(name.substr(p.size()));
    if (r < 1 || r > n) return std::nullopt;
    return Entry{kind, r - 1, 0};
  }
  return std::nullopt;
}

std::string matrix_name(char m, int r, int k, int n) {
  return n > 9 ? fmt::format("{}{}_{}", m, r, k) : fmt::format("{}{}{}", m, r, k);
}

/// "M11..M22, C11..C22, c1, c2, g1, g2, tau1, tau2, K, P", the ranges short.
std::string names_text(int n) {
  if (n <= 2) {
    std::string out;
    for (const char* m : {"M", "C"})
      for (int r = 1; r <= n; ++r)
        for (int k = 1; k <= n; ++k) out += fmt::format("{}{}{}, ", m, r, k);
    for (const char* v : {"c", "g", "tau"})
      for (int r = 1; r <= n; ++r) out += fmt::format("{}{}, ", v, r);
    return out + "K, P";
  }
  auto range = [](const std::string& a, const std::string& b) { return a + ".." + b; };
  return range(matrix_name('M', 1, 1, n), matrix_name('M', n, n, n)) + ", " +
         range(matrix_name('C', 1, 1, n), matrix_name('C', n, n, n)) + ", " + range("c1", "c" + std::to_string(n)) + ", " +
         range("g1", "g" + std::to_string(n)) + ", " + range("tau1", "tau" + std::to_string(n)) + ", K, P";
}

/// The 1-based column of byte `at` of `line`, counted in characters (code points).
int column(const std::string& line, std::size_t at) {
  int col = 1;
  for (std::size_t i = 0; i < at && i < line.size(); ++i)
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++col;
  return col;
}

/// The token of `text` at `at` for a message: a word or a number, or one character.
std::string token_at(const std::string& text, std::size_t at) {
  if (at >= text.size()) return "the end of the expression";
  std::size_t end = at;
  const auto word = [](unsigned char ch) { return std::isalnum(ch) || ch == '_' || ch == '.'; };
  while (end < text.size() && word(static_cast<unsigned char>(text[end]))) ++end;
  if (end == at) {
    end = at + 1;
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
  }
  return description::quote(text.substr(at, end - at));
}

/// What a syntax error at `at` of `text` expected: an operand after an operator or at the start,
/// a closing parenthesis at the end of an open one, an operator after an operand.
std::string expected_at(const std::string& text, std::size_t at) {
  int open = 0;
  char previous = 0;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '(') ++open;
    if (text[i] == ')') --open;
    if (!std::isspace(static_cast<unsigned char>(text[i]))) previous = text[i];
  }
  if (previous == 0 || std::string("+-*/^(,").find(previous) != std::string::npos) return "a number, a symbol or '('";
  if (at >= text.size() && open > 0) return "')'";
  if (at < text.size() && text[at] == ')') return "an operator (+, -, *, /, ^) or the end";
  return std::string("an operator (+, -, *, /, ^)") + (open > 0 ? " or ')'" : " or the end");
}

/// The symbols of an answer and how print names them.
struct Symbols {
  GiNaC::symtab table;                                       // name -> symbol (and pi)
  std::vector<std::string> names;                            // in print's order
  std::vector<std::pair<std::string, std::string>> aliases;  // print's Unicode spelling -> name, longest first
};

Symbols symbols_of(const model::Model& model) {
  Symbols s;
  std::vector<GiNaC::symbol> all;
  for (const auto& p : model.parameters) all.push_back(p.symbol);
  for (const auto& j : model.joints) all.push_back(j.q);
  for (const auto& j : model.joints) all.push_back(j.qd);
  for (const auto& j : model.joints) all.push_back(j.qdd);
  const ExpressionPrinter unicode(model, Style::unicode);
  std::map<std::string, int> spelled;
  for (const auto& sym : all) ++spelled[unicode.info(sym).unicode];
  for (const auto& sym : all) {
    s.table[sym.get_name()] = sym;
    s.names.push_back(sym.get_name());
    const std::string u = unicode.info(sym).unicode;
    if (u != sym.get_name() && spelled[u] == 1) s.aliases.emplace_back(u, sym.get_name());
  }
  s.table["pi"] = GiNaC::Pi;
  std::sort(s.aliases.begin(), s.aliases.end(),
            [](const auto& a, const auto& b) { return a.first.size() != b.first.size() ? a.first.size() > b.first.size() : a.first < b.first; });
  return s;
}

/// Up to three names nearest to `word`: the names with its index whose base holds the word's base
/// letters in order (th1: theta1, thetad1, thetadd1), else did_you_mean's nearest.
std::string nearest(const std::string& word, const std::vector<std::string>& names) {
  const auto [base, index] = split_name(word);
  std::vector<std::string> out;
  for (const std::string& name : names) {
    const auto [nbase, nindex] = split_name(name);
    if (nindex != index || base.empty()) continue;
    std::size_t at = 0;
    for (char ch : nbase)
      if (at < base.size() && std::tolower(static_cast<unsigned char>(ch)) == std::tolower(static_cast<unsigned char>(base[at]))) ++at;
    if (at == base.size() && std::tolower(static_cast<unsigned char>(nbase[0])) == std::tolower(static_cast<unsigned char>(base[0])))
      out.push_back(name);
  }
  std::stable_sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) { return a.size() < b.size(); });
  if (out.size() > 3) out.resize(3);
  if (out.empty()) return description::did_you_mean(word, names);
  for (std::string& name : out) name = "'" + name + "'";
  return " (did you mean " + join(out, " or ") + "?)";
}

/// Decimals the student wrote (GiNaC reads 0.1 as a float) as the exact numbers they say: 1/10.
ex exact_decimals(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    if (n.is_real() && !n.is_rational()) return model::decimal(n.to_double());
    return e;
  }
  if (e.nops() == 0) return e;
  return e.map([](const ex& x) { return exact_decimals(x); });
}

/// Reads the answers of one input, adding every problem to `problems`.
class Reader {
 public:
  Reader(const model::Model& model, description::Problems& problems)
      : model_(model), n_(model.dof()), symbols_(symbols_of(model)), problems_(problems) {}

  void read(const AnswerInput& input, std::vector<Answer>& out) {
    if (input.single) {
      const model::Location at{input.file, 1, 1};
      if (input.text.find_first_of("\n\r") != std::string::npos)
        return problems_.add(at, "", "expected one NAME = expression, found " + description::quote(input.text));
      if (input.text.find_first_not_of(" \t") == std::string::npos || input.text.find('#') == 0)
        return problems_.add(at, "", "expected NAME = expression (M11 = m1*L1^2 + ...), found nothing");
      line(input.file, 1, input.text, false, out);
      return;
    }
    std::size_t start = 0;
    int number = 0;
    while (start <= input.text.size()) {
      std::size_t end = input.text.find('\n', start);
      if (end == std::string::npos) end = input.text.size();
      std::string text = input.text.substr(start, end - start);
      if (!text.empty() && text.back() == '\r') text.pop_back();
      ++number;
      line(input.file, number, text, true, out);
      if (end == input.text.size()) break;
      start = end + 1;
    }
  }

 private:
  void line(const std::string& file, int number, const std::string& text, bool comments, std::vector<Answer>& out) {
    const auto at = [&](std::size_t byte) { return model::Location{file, number, column(text, byte)}; };
    std::string content = text;
    if (comments) content = content.substr(0, content.find('#'));
    const std::size_t first = content.find_first_not_of(" \t");
    if (first == std::string::npos) return;
    if (const auto problem = description::text_problem(text)) return problems_.add(at(first), "", *problem);
    const std::size_t equals = content.find('=');
    if (equals == std::string::npos)
      return problems_.add(at(first), "", "expected NAME = expression, found " + description::quote(content.substr(first)));
    std::string name = content.substr(first, equals - first);
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
    if (name.empty()) return problems_.add(at(first), "", "expected a NAME before '=' (M11, c1, g1, tau1, C12, K, P), found nothing");
    const std::optional<Entry> entry = entry_of(name, n_);
    if (!entry) {
      std::string message = "expected one of " + names_text(n_) + " (" + model_.name + " has " + std::to_string(n_) +
                            (n_ == 1 ? " joint" : " joints") + "), found " + description::quote(name);
      const bool all_digits = name.size() == 4 && std::isdigit(static_cast<unsigned char>(name[1]));
      if (n_ > 9 && (name[0] == 'M' || name[0] == 'C') && name.find('_') == std::string::npos && all_digits)
        message += " (above 9 joints, write row and column apart: M1_10)";
      else if (!entry_of(name, 9))  // not M31 of a 2R, which names a quantity the robot lacks, but a misspelling
        message += description::did_you_mean(name, answer_names(model_));
      return problems_.add(at(first), name, message);
    }
    const std::size_t expression_start = content.find_first_not_of(" \t", equals + 1);
    if (expression_start == std::string::npos)
      return problems_.add(at(equals + 1), name, "expected an expression after '=', found nothing");
    std::string expression = content.substr(expression_start);
    while (!expression.empty() && (expression.back() == ' ' || expression.back() == '\t')) expression.pop_back();
    const auto expression_at = [&](std::size_t byte) { return at(expression_start + byte); };
    const std::optional<ex> value = parse(expression, name, expression_at);
    if (!value) return;
    if (const auto seen = seen_.find(*entry); seen != seen_.end())
      return problems_.add(at(first), name, "given twice (first at " + seen->second.str() + ")");
    seen_[*entry] = at(first);
    out.push_back({name, *entry, *value, at(first)});
  }

  template <class At>
  std::optional<ex> parse(const std::string& text, const std::string& field, const At& at) {
    // print's Unicode names (θ₁, θ̇₁, m₂) read as the names they print: theta1, thetad1, m2.
    std::string ascii;
    std::vector<std::size_t> origin;  // the byte of `text` each byte of `ascii` came from
    for (std::size_t i = 0; i < text.size();) {
      const auto word = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
      bool found = false;
      if (i == 0 || !word(text[i - 1]))
        for (const auto& [spelling, name] : symbols_.aliases)
          if (text.compare(i, spelling.size(), spelling) == 0 &&
              (i + spelling.size() == text.size() || !word(text[i + spelling.size()]))) {
            ascii += name;
            origin.insert(origin.end(), name.size(), i);
            i += spelling.size();
            found = true;
            break;
          }
      if (found) continue;
      if (static_cast<unsigned char>(text[i]) < 0x80) {
        ascii += text[i];
        origin.push_back(i++);
        continue;
      }
      const std::string character = token_at(text, i);
      std::string hint = "";
      if (character == "'²'" || character == "'³'") hint = " (a power is written ^2)";
      if (character == "'·'" || character == "'×'") hint = " (a product is written *)";
      problems_.add(at(i), field,
                    "expected a number, a symbol, an operator (+, -, *, /, ^) or parentheses, found " + character + hint);
      return std::nullopt;
    }
    origin.push_back(text.size());
    const auto back = [&](std::size_t byte) { return at(origin[std::min(byte, origin.size() - 1)]); };

    bool unknown = false;
    static const std::regex word("[A-Za-z_][A-Za-z0-9_]*");
    for (auto it = std::sregex_iterator(ascii.begin(), ascii.end(), word); it != std::sregex_iterator(); ++it) {
      const std::string w = it->str();
      const auto pos = static_cast<std::size_t>(it->position());
      // Digits before a letter belong to a number such as 1e-3.
      if (pos > 0 && (std::isdigit(static_cast<unsigned char>(ascii[pos - 1])) || ascii[pos - 1] == '.')) continue;
      if (symbols_.table.count(w) || description::expression_functions().count(w)) continue;
      const std::string hint = entry_of(w, n_) ? " (an answer cannot use another's name: write its expression)"
                                               : nearest(w, symbols_.names);
      problems_.add(back(pos), field,
                    "expected a symbol of " + model_.name + " (" + join(symbols_.names) + ", pi), found " +
                        description::quote(w) + hint);
      unknown = true;
    }
    if (unknown) return std::nullopt;
    if (const auto problem = description::expression_problem_at(ascii)) {
      if (problem->syntax)
        problems_.add(back(problem->offset), field,
                      "expected " + expected_at(ascii, problem->offset) + ", found " + token_at(ascii, problem->offset));
      else
        problems_.add(back(problem->offset), field, problem->message);
      return std::nullopt;
    }
    try {
      GiNaC::parser reader(symbols_.table, true);
      return exact_decimals(reader(ascii));
    } catch (const std::exception&) {
      problems_.add(back(0), field,
                    "expected an expression over the symbols of " + model_.name + ", found " + description::quote(text));
      return std::nullopt;
    }
  }

  const model::Model& model_;
  int n_;
  Symbols symbols_;
  description::Problems& problems_;
  std::map<Entry, model::Location> seen_;
};

// ---------------------------------------------------------------------------------------------
// The comparison.

using Terms = std::map<ex, GiNaC::numeric, GiNaC::ex_is_less>;

/// An expanded expression as monomial -> numeric coefficient.
Terms terms_of(const ex& e) {
  Terms out;
  const auto add = [&](const ex& t) {
    GiNaC::numeric coefficient = 1;
    ex rest = 1;
    if (GiNaC::is_a<GiNaC::mul>(t)) {
      for (const ex& f : t)
        if (GiNaC::is_a<GiNaC::numeric>(f)) coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
        else rest *= f;
    } else if (GiNaC::is_a<GiNaC::numeric>(t)) {
      coefficient = GiNaC::ex_to<GiNaC::numeric>(t);
    } else {
      rest = t;
    }
    out[rest] += coefficient;
  };
  if (GiNaC::is_a<GiNaC::add>(e))
    for (const ex& t : e) add(t);
  else if (!e.is_zero())
    add(e);
  return out;
}

bool same_number(const GiNaC::numeric& a, const GiNaC::numeric& b) {
  if (a == b) return true;
  if (a.is_rational() && b.is_rational()) return false;
  const double x = a.to_double(), y = b.to_double();
  return std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y));
}

struct Verdict {
  bool equal = false;
  std::vector<std::string> lines;  // what differs, one line each
};

class Comparison {
 public:
  Comparison(const model::Model& model, const symbolic::Equations& eq, const CheckOptions& options)
      : model_(model),
        eq_(eq),
        printer_(model, options.ascii ? Style::ascii : Style::unicode),
        order_(model, Style::ginac),
        masses_(mass_symbols(model)) {}

  ex normal_form(const ex& e) const { return symbolic::linearize_trig(e.expand(), eq_.angles).expand(); }

  /// True if a and b are equal: their difference in the normal form is 0, over a common
  /// denominator, or rounding of floating-point numbers of the description.
  bool equal(const ex& a, const ex& b) const {
    const ex d = normal_form(a - b);
    if (d.is_zero()) return true;
    if (d.normal().is_zero()) return true;
    return symbolic::is_float_noise(d, normal_form(b));
  }

  ex expected(const Entry& e) const {
    switch (e.kind) {
      case Kind::M: return eq_.M(e.row, e.col);
      case Kind::C: return eq_.C(e.row, e.col);
      case Kind::c: return eq_.c(e.row, 0);
      case Kind::g: return eq_.g(e.row, 0);
      case Kind::tau: return eq_.tau(e.row, 0) + eq_.friction(e.row, 0);
      case Kind::K: return eq_.K;
      case Kind::P: return eq_.P;
    }
    return 0;
  }

  Verdict compare(const Answer& a) const {
    const ex theirs = expected(a.entry);
    Verdict v;
    v.equal = equal(a.value, theirs);
    if (v.equal) return v;
    const ex yours = normal_form(a.value), eomgens = normal_form(theirs);
    const ex difference = (yours - eomgens).expand();
    ex grouped = difference;
    try {
      grouped = group_for_reading(difference, masses_, order_);
    } catch (const std::exception&) {  // the expanded form then
    }
    v.lines.push_back("yours - eomgen's = " + printer_.print(grouped));
    // The terms, of the numerators over one denominator (the closed form of a composite body
    // divides by its mass, m1 + m2, and multiplies by it again), in the printing order.
    const ex fy = yours.normal().numer_denom(), fe = eomgens.normal().numer_denom();
    const ex denominator = GiNaC::lcm(fy.op(1).expand(), fe.op(1).expand());
    const auto numerator = [&](const ex& f) {
      ex factor;
      if (!GiNaC::divide(denominator, f.op(1).expand(), factor)) factor = (denominator / f.op(1)).normal();
      return normal_form(f.op(0) * factor);
    };
    const Terms mine = terms_of(numerator(fy)), reference = terms_of(numerator(fe));
    Terms keys = reference;
    for (const auto& [monomial, coefficient] : mine) keys.emplace(monomial, coefficient);
    ex all = 0;
    for (const auto& [monomial, coefficient] : keys) all += monomial;
    std::vector<std::string> missing, extra, sign, coefficient;
    for (const ex& monomial : printer_.ordered_terms(all.expand())) {
      const auto m = mine.find(monomial), r = reference.find(monomial);
      const GiNaC::numeric cm = m == mine.end() ? GiNaC::numeric(0) : m->second;
      const GiNaC::numeric cr = r == reference.end() ? GiNaC::numeric(0) : r->second;
      if (same_number(cm, cr)) continue;
      if (cm.is_zero()) missing.push_back(printer_.print(cr * monomial / denominator));
      else if (cr.is_zero()) extra.push_back(printer_.print(cm * monomial / denominator));
      else if (cm == -cr) sign.push_back(printer_.print(cr * monomial / denominator) + " (yours " + printer_.print(cm * monomial / denominator) + ")");
      else coefficient.push_back(printer_.print(cr * monomial / denominator) + " (yours " + printer_.print(cm * monomial / denominator) + ")");
    }
    for (const std::string& t : missing) v.lines.push_back("missing: " + t);
    for (const std::string& t : extra) v.lines.push_back("extra: " + t);
    for (const std::string& t : sign) v.lines.push_back("wrong sign: " + t);
    for (const std::string& t : coefficient) v.lines.push_back("wrong coefficient: " + t);
    v.lines.push_back(state_where_different(a.value, theirs));
    return v;
  }

  /// C qd = c for row r of the answers' C (every entry given).
  bool row_gives_c(const std::vector<ex>& row, int r) const {
    ex product = 0;
    for (int k = 0; k < model_.dof(); ++k) product += row[static_cast<std::size_t>(k)] * eq_.qd[static_cast<std::size_t>(k)];
    return equal(product, eq_.c(r, 0));
  }

  const ExpressionPrinter& printer() const { return printer_; }

 private:
  /// A state (every symbol's value) where the two differ, with both values; the robot's defaults
  /// and a fixed state first, then states drawn with a fixed seed.
  std::string state_where_different(const ex& yours, const ex& eomgens) const {
    std::vector<GiNaC::symbol> symbols;
    std::vector<double> defaults;
    for (const auto& p : model_.parameters) symbols.push_back(p.symbol), defaults.push_back(p.value);
    const std::size_t parameters = symbols.size();
    const int n = model_.dof();
    for (const auto* part : {&eq_.q, &eq_.qd, &eq_.qdd}) symbols.insert(symbols.end(), part->begin(), part->end());
    static const double fixed[3][6] = {
        {0.3, 0.7, -0.4, 1.1, -0.9, 0.2}, {0.5, -0.8, 0.6, -0.2, 0.9, -0.6}, {1.2, -0.7, 0.4, 0.8, -1.1, 0.3}};
    constexpr int attempts = 50;
    for (int attempt = 0; attempt < attempts; ++attempt) {
      std::mt19937 random(static_cast<unsigned>(attempt));
      std::uniform_real_distribution<double> uniform(-1.5, 1.5);
      const auto round = [](double x) { return std::round(x * 100) / 100; };
      std::vector<double> values = defaults;
      for (std::size_t k = 0; k < parameters && attempt >= attempts / 2; ++k)
        values[k] = round(defaults[k] + uniform(random) / 3 * std::max(1.0, std::abs(defaults[k])));
      for (int part = 0; part < 3; ++part)
        for (int j = 0; j < n; ++j) values.push_back(attempt == 0 ? fixed[part][j % 6] : round(uniform(random)));
      GiNaC::exmap at;
      for (std::size_t k = 0; k < symbols.size(); ++k) at[symbols[k]] = values[k];
      double y = 0, e = 0;
      try {
        y = model::evaluate(yours, at);
        e = model::evaluate(eomgens, at);
      } catch (const std::exception&) {
        continue;  // not finite or not real there (a division by 0): another state
      }
      if (!(std::abs(y - e) > 1e-9 * std::max({1.0, std::abs(y), std::abs(e)}))) continue;
      std::vector<std::string> assignments;
      for (std::size_t k = 0; k < symbols.size(); ++k)
        assignments.push_back(printer_.print(symbols[k]) + " = " + model::shortest_decimal(values[k]));
      return "at " + join(assignments) + ":\n      yours " + fmt::format("{:.10g}", y) + ", eomgen's " + fmt::format("{:.10g}", e);
    }
    return "no difference in value at " + std::to_string(attempts) +
           " states tried: the normal form of sines and cosines does not reduce the difference to 0 (an identity of other "
           "functions?)";
  }

  const model::Model& model_;
  const symbolic::Equations& eq_;
  ExpressionPrinter printer_, order_;
  std::vector<GiNaC::symbol> masses_;
};

}  // namespace

AnswerInput read_answer_file(const std::string& path) {
  AnswerInput input{path, "", false};
  if (const auto problem = description::read_input_file(path, true, input.text))
    throw DescriptionError(model::Location{path}, "",
                           problem->not_a_file ? problem->why + " (expected a file of answers, NAME = expression per line)"
                                               : "cannot open the file: " + problem->why);
  return input;
}

std::vector<std::string> answer_names(const model::Model& model) {
  const int n = model.dof();
  std::vector<std::string> out;
  for (char m : {'M', 'C'})
    for (int r = 1; r <= n; ++r)
      for (int k = 1; k <= n; ++k) out.push_back(matrix_name(m, r, k, n));
  for (const char* v : {"c", "g", "tau"})
    for (int r = 1; r <= n; ++r) out.push_back(v + std::to_string(r));
  out.insert(out.end(), {"K", "P"});
  return out;
}

CheckResult check(const model::Model& model, const std::vector<AnswerInput>& inputs, const CheckOptions& options) {
  description::Problems problems;
  Reader reader(model, problems);
  std::vector<Answer> answers;
  for (const AnswerInput& input : inputs) reader.read(input, answers);
  problems.raise();
  if (answers.empty())
    throw DescriptionError(model::Location{inputs.empty() ? std::string("check") : inputs.front().file}, "",
                           "expected at least one NAME = expression, found none");

  const symbolic::Equations eq = symbolic::derive_closed_form(model);
  const Comparison comparison(model, eq, options);
  std::vector<Verdict> verdicts;
  for (const Answer& a : answers) verdicts.push_back(comparison.compare(a));

  // C is not unique: a row of the answers' C that is not the Christoffel one may still give c.
  const int n = model.dof();
  const printing::VectorNames v = printing::vector_names(model, options.ascii ? Style::ascii : Style::unicode);
  for (int r = 0; r < n; ++r) {
    std::vector<ex> row(static_cast<std::size_t>(n));
    std::vector<std::size_t> given(static_cast<std::size_t>(n), answers.size());
    for (std::size_t k = 0; k < answers.size(); ++k)
      if (answers[k].entry.kind == Kind::C && answers[k].entry.row == r) {
        row[static_cast<std::size_t>(answers[k].entry.col)] = answers[k].value;
        given[static_cast<std::size_t>(answers[k].entry.col)] = k;
      }
    const bool whole = std::none_of(given.begin(), given.end(), [&](std::size_t k) { return k == answers.size(); });
    bool differs = false;
    for (std::size_t k : given)
      if (k < answers.size() && !verdicts[k].equal) differs = true;
    if (!differs) continue;
    std::string note;
    if (!whole)
      note = "C " + v.qd + " = c not checked: give every entry of row " + std::to_string(r + 1) + " of C";
    else if (comparison.row_gives_c(row, r))
      note = "not the Christoffel C, but C " + v.qd + " = c holds (row " + std::to_string(r + 1) +
             "): C is not unique; eomgen's is the Christoffel form";
    else
      note = "and C " + v.qd + " = c does not hold for row " + std::to_string(r + 1);
    for (std::size_t k : given)
      if (k < answers.size() && !verdicts[k].equal) verdicts[k].lines.insert(verdicts[k].lines.begin(), note);
  }

  CheckResult result;
  result.answers = static_cast<int>(answers.size());
  std::vector<std::string> sources, differing;
  for (const AnswerInput& input : inputs)
    if (std::find(sources.begin(), sources.end(), input.single ? "--expr" : input.file) == sources.end())
      sources.push_back(input.single ? "--expr" : input.file);
  for (std::string& s : sources) s = escape::terminal(model::Text(s));
  std::ostringstream out;
  out << model.name << ": " << answers.size() << (answers.size() == 1 ? " answer" : " answers") << " (" << join(sources)
      << ") against eomgen's closed form\n";
  for (std::size_t k = 0; k < answers.size(); ++k) {
    const std::string name = escape::terminal(model::Text(answers[k].name));
    out << "  " << name << ": " << (verdicts[k].equal ? "equal" : "differs") << "\n";
    for (const std::string& line : verdicts[k].lines) out << "    " << line << "\n";
    if (!verdicts[k].equal) differing.push_back(name);
  }
  result.differing = static_cast<int>(differing.size());
  if (differing.empty())
    out << (answers.size() == 1 ? "equal\n" : "all " + std::to_string(answers.size()) + " equal\n");
  else
    out << answers.size() - differing.size() << " equal, " << differing.size() << (differing.size() == 1 ? " differs: " : " differ: ")
        << join(differing) << "\n";
  result.text = out.str();
  return result;
}

}  // namespace eomgen::emit
