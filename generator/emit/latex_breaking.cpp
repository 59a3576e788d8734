#include "emit/latex_breaking.hpp"

#include <cctype>
#include <set>

namespace eomgen::emit {

std::size_t latex_width(const std::string& s) {
  static const std::set<std::string> silent = {"dot", "ddot", "mathbf", "boldsymbol", "frac", "left", "right",
                                               "operatorname", "mathrm", "quad", "bigl", "bigr"};
  static const std::set<std::string> functions = {"sin", "cos", "tan", "exp", "log", "ln", "sinh", "cosh", "tanh"};
  std::size_t width = 0;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == '\\') {
      std::size_t j = i + 1;
      while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
      if (j == i + 1) {  // \\ or an escaped character
        width += 1;
        i += 2;
        continue;
      }
      const std::string word = s.substr(i + 1, j - i - 1);
      width += silent.count(word) ? 0 : functions.count(word) ? word.size() : 1;
      i = j;
      continue;
    }
    const char ch = s[i++];
    if (ch == '+' || ch == '-' || ch == '=')
      width += 2;
    else if (ch != '{' && ch != '}' && ch != ' ' && ch != '_' && ch != '^' && ch != '&')
      width += 1;
  }
  return width;
}

namespace {

/// The terms of a sum's text, split at " + " and " - " outside braces and parentheses; a leading
/// "-" makes the first term negative.
std::vector<SignedTerm> split_sum(const std::string& text) {
  std::vector<SignedTerm> out;
  std::size_t start = 0;
  bool negative = false;
  if (!text.empty() && text[0] == '-') negative = true, start = 1;
  int depth = 0;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '{' || ch == '(' || ch == '[') ++depth;
    if (ch == '}' || ch == ')' || ch == ']') --depth;
    if (depth == 0 && ch == ' ' && i + 2 < text.size() && (text[i + 1] == '+' || text[i + 1] == '-') && text[i + 2] == ' ') {
      out.push_back({negative, text.substr(start, i - start)});
      negative = text[i + 1] == '-';
      start = i + 3;
      i += 2;
    }
  }
  out.push_back({negative, text.substr(start)});
  return out;
}

/// The parenthesized group of `text` to break inside: at brace depth 0, not after \left, not a
/// function's argument (a letter before it), holding a sum; the widest. {npos, npos} if none.
std::pair<std::size_t, std::size_t> widest_group(const std::string& text) {
  std::pair<std::size_t, std::size_t> best{std::string::npos, std::string::npos};
  std::size_t best_width = 0;
  int braces = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '{') ++braces;
    if (ch == '}') --braces;
    if (ch != '(' || braces != 0) continue;
    if (i > 0 && std::isalpha(static_cast<unsigned char>(text[i - 1]))) continue;  // \left( or \cos(
    int depth = 0;
    std::size_t close = std::string::npos;
    for (std::size_t j = i; j < text.size(); ++j) {
      if (text[j] == '(') ++depth;
      if (text[j] == ')' && --depth == 0) {
        close = j;
        break;
      }
    }
    if (close == std::string::npos) break;
    const std::string inner = text.substr(i + 1, close - i - 1);
    const std::size_t w = latex_width(inner);
    if (split_sum(inner).size() > 1 && w > best_width) best = {i, close}, best_width = w;
    i = close;
  }
  return best;
}

void split_into(std::vector<SignedTerm>& out, const SignedTerm& term, std::size_t limit) {
  if (latex_width(term.text) <= limit) {
    out.push_back(term);
    return;
  }
  const auto [open, close] = widest_group(term.text);
  if (open == std::string::npos) {
    out.push_back(term);
    return;
  }
  std::vector<SignedTerm> inner;
  for (const SignedTerm& t : split_sum(term.text.substr(open + 1, close - open - 1))) split_into(inner, t, limit);
  // The first inner piece's sign is written inside the parenthesis; the term's own goes outside.
  SignedTerm first{term.negative, term.text.substr(0, open + 1) + (inner.front().negative ? "-" : "") + inner.front().text};
  out.push_back(first);
  for (std::size_t k = 1; k < inner.size(); ++k) out.push_back(inner[k]);
  out.back().text += term.text.substr(close);
}

}  // namespace

std::vector<SignedTerm> split_wide_terms(const std::vector<SignedTerm>& terms, std::size_t limit) {
  std::vector<SignedTerm> out;
  for (const SignedTerm& t : terms) split_into(out, t, limit);
  return out;
}

std::string latex_lines(const std::vector<SignedTerm>& terms, bool new_line, std::size_t limit) {
  std::string out;
  std::size_t width = 0;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const SignedTerm& t = terms[i];
    const std::size_t w = latex_width(t.text) + 2;
    if (i == 0 ? new_line : width + w > limit) {
      out += " \\\\\n  &\\quad " + std::string(t.negative ? "- " : "+ ");
      width = w;
    } else if (i == 0) {
      out += t.negative ? "-" : "";
      width = w;
    } else {
      out += t.negative ? " - " : " + ";
      width += w;
    }
    out += t.text;
  }
  return terms.empty() && !new_line ? "0" : out;
}

bool latex_fits(std::size_t width, std::size_t label_width) { return width + label_width + 4 <= latex_row_width; }

std::string latex_fitted(const std::vector<SignedTerm>& terms, std::size_t label_width) {
  if (latex_fits(latex_width(ExpressionPrinter::join(terms)), label_width)) return latex_lines(terms, false, std::string::npos);
  // The \quad of a continuation line and the " = " take some 4 units of the row.
  const std::size_t limit = latex_row_width > label_width + 24 ? latex_row_width - label_width - 6 : 18;
  return latex_lines(split_wide_terms(terms, limit), false, limit);
}

}  // namespace eomgen::emit
