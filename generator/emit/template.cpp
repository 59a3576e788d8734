#include "emit/template.hpp"

#include <set>

namespace eomgen::emit {

namespace {

bool is_identifier(std::string_view s) {
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  for (char ch : s)
    if (!(ch == '_' || (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9'))) return false;
  return true;
}

/// Renders one template, line by line, remembering which variables it used.
class Renderer {
 public:
  Renderer(std::string_view name, const std::map<std::string, std::string>& variables)
      : name_(name), variables_(variables) {}

  std::string run(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (size_t start = 0; start < text.size(); ++line_number_) {
      const size_t newline = text.find('\n', start);
      size_t end = newline == std::string_view::npos ? text.size() : newline;
      const size_t next = newline == std::string_view::npos ? text.size() : newline + 1;
      if (end > start && text[end - 1] == '\r') --end;  // "\r\n" ends a line too
      line(text.substr(start, end - start), text.substr(end, next - end), out);
      start = next;
    }
    std::string unused;
    int count = 0;
    for (const auto& [variable, value] : variables_)
      if (!used_.count(variable)) unused += std::string(count++ ? ", " : "") + "\"" + variable + "\"";
    if (count > 0)
      throw EmitError("template " + std::string(name_), std::string(count == 1 ? "variable " : "variables ") + unused +
                      (count == 1 ? " is" : " are") + " given but never used");
    return out;
  }

 private:
  /// One line of the template without its end, and the end ("\n", "\r\n" or "" at the end of the text).
  void line(std::string_view text, std::string_view end, std::string& out) {
    const size_t indent = text.find_first_not_of(" \t");
    if (indent != std::string_view::npos && text[indent] == '$' && text.size() - indent > 2 && text.back() == '$') {
      const std::string_view id = text.substr(indent + 1, text.size() - indent - 2);
      if (is_identifier(id)) {
        const std::string& value = lookup(id, text, indent);
        if (value.empty()) return;
        for (size_t from = 0;;) {
          const size_t stop = value.find('\n', from);
          const std::string_view piece = std::string_view(value).substr(from, stop == std::string::npos ? std::string::npos : stop - from);
          if (!piece.empty()) out.append(text.substr(0, indent)).append(piece);
          if (stop == std::string::npos) break;
          out += '\n';
          from = stop + 1;
        }
        out.append(end);
        return;
      }
    }
    for (size_t i = 0; i < text.size();) {
      const size_t dollar = text.find('$', i);
      out.append(text.substr(i, dollar == std::string_view::npos ? std::string_view::npos : dollar - i));
      if (dollar == std::string_view::npos) break;
      const size_t close = text.find('$', dollar + 1);
      if (close == std::string_view::npos)
        fail(text, dollar, "'$' without a closing '$' on its line (write $$ for a literal '$')");
      const std::string_view id = text.substr(dollar + 1, close - dollar - 1);
      if (id.empty())
        out += '$';
      else if (!is_identifier(id))
        fail(text, dollar, "\"$" + std::string(id) + "$\" is not a placeholder: expected an identifier between the '$'s (write $$ for a literal '$')");
      else
        out += lookup(id, text, dollar);
      i = close + 1;
    }
    out.append(end);
  }

  const std::string& lookup(std::string_view id, std::string_view text, size_t at) {
    const auto found = variables_.find(std::string(id));
    if (found == variables_.end()) {
      std::string given;
      for (const auto& [variable, value] : variables_) given += (given.empty() ? "" : ", ") + variable;
      fail(text, at, "$" + std::string(id) + "$ has no variable (" + (given.empty() ? "none given" : "given: " + given) + ")");
    }
    used_.insert(found->first);
    return found->second;
  }

  [[noreturn]] void fail(std::string_view text, size_t at, const std::string& message) const {
    int column = 1;  // in UTF-8 characters: continuation bytes do not count
    for (size_t i = 0; i < at; ++i)
      if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
    throw EmitError("template " + std::string(name_) + ":" + std::to_string(line_number_) + ":" + std::to_string(column), message);
  }

  std::string_view name_;
  const std::map<std::string, std::string>& variables_;
  std::set<std::string> used_;
  int line_number_ = 1;
};

}  // namespace

std::string render(std::string_view name, std::string_view text, const std::map<std::string, std::string>& variables) {
  return Renderer(name, variables).run(text);
}

std::string template_lines(std::string text) {
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

std::string_view embedded_template(std::string_view name) {
  const auto& all = embedded_templates();
  const auto found = all.find(name);
  if (found != all.end()) return found->second;
  std::string known;
  for (const auto& [file, text] : all) known += (known.empty() ? "" : ", ") + std::string(file);
  throw EmitError("template " + std::string(name), "no such embedded template (" +
                  (known.empty() ? "none are embedded" : "known: " + known) + ")");
}

}  // namespace eomgen::emit
