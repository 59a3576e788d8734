#include "description/xacro.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "description/checks.hpp"
#include "description/input_file.hpp"
#include "description/urdf.hpp"
#include "description/xml.hpp"
#include "error.hpp"

extern char** environ;

namespace eomgen::description {

namespace {

using model::Location;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

[[noreturn]] void fail(const Location& where, const std::string& field, const std::string& message) {
  throw DescriptionError(where, field, message);
}

std::string outside(const std::string& construct) {
  return construct + " is outside the xacro subset eomgen's built-in expander reads (install ROS's xacro to expand it)";
}

// ---------------------------------------------------------------------------------------------
// The XML tree the expander reads and writes

struct Node {
  enum class Kind { element, text, comment };
  Kind kind = Kind::element;
  std::string name;  // an element's tag; a text's or a comment's text
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<Node> children;
  Location where;

  const std::string* attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
  void set_attribute(const std::string& key, const std::string& value) {
    for (auto& [k, v] : attributes)
      if (k == key) {
        v = value;
        return;
      }
    attributes.emplace_back(key, value);
  }
};

bool blank(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

int newlines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

/// The tree of a parsed document, with the source of every node. tinyxml2 drops the blank text
/// between tags; a blank line after a comment is kept as a blank text node, because xacro keeps
/// a comment that a blank line parts from the xacro element after it.
Node convert(const XmlDocument& document, const XMLElement* element) {
  Node node;
  node.name = element->Name();
  node.where = document.at(element);
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a != nullptr; a = a->Next())
    node.attributes.emplace_back(a->Name(), a->Value());
  int comment_end = -1;  // the last line of the comment just read, or -1
  for (const XMLNode* child = element->FirstChild(); child != nullptr; child = child->NextSibling()) {
    if (comment_end >= 0 && child->GetLineNum() - comment_end >= 2) {
      Node gap;
      gap.kind = Node::Kind::text;
      gap.name = "\n\n";
      node.children.push_back(std::move(gap));
    }
    comment_end = -1;
    if (const XMLElement* e = child->ToElement()) {
      node.children.push_back(convert(document, e));
    } else if (const tinyxml2::XMLText* t = child->ToText()) {
      Node text;
      text.kind = Node::Kind::text;
      text.name = t->Value();
      text.where = {node.where.file, t->GetLineNum(), 0};
      node.children.push_back(std::move(text));
    } else if (const tinyxml2::XMLComment* c = child->ToComment()) {
      Node comment;
      comment.kind = Node::Kind::comment;
      comment.name = c->Value();
      comment.where = {node.where.file, c->GetLineNum(), 0};
      comment_end = c->GetLineNum() + newlines(comment.name);
      node.children.push_back(std::move(comment));
    }
  }
  return node;
}

// ---------------------------------------------------------------------------------------------
// Values: the Python values xacro's expressions compute

struct Value;
using List = std::vector<Value>;
using Dict = std::vector<std::pair<std::string, Value>>;  // in insertion order, as Python's dict

struct Value {
  enum class Kind { none, boolean, integer, real, string, list, dict, function, module, block };
  Kind kind = Kind::none;
  bool b = false;
  long long i = 0;
  double d = 0;
  std::string s;                        // a string; a function's or a module's name
  std::shared_ptr<const List> list;     // a list; a bound method's object (its first element)
  std::shared_ptr<const Dict> dict;
  std::shared_ptr<const Node> node;     // a block
  bool content_only = false;            // a block inserted as its content (**block, a property)

  static Value boolean(bool x) { Value v; v.kind = Kind::boolean; v.b = x; return v; }
  static Value integer(long long x) { Value v; v.kind = Kind::integer; v.i = x; return v; }
  static Value real(double x) { Value v; v.kind = Kind::real; v.d = x; return v; }
  static Value string(std::string x) { Value v; v.kind = Kind::string; v.s = std::move(x); return v; }
  static Value of_list(List x) { Value v; v.kind = Kind::list; v.list = std::make_shared<const List>(std::move(x)); return v; }
  static Value of_dict(Dict x) { Value v; v.kind = Kind::dict; v.dict = std::make_shared<const Dict>(std::move(x)); return v; }
  static Value function(std::string name, std::optional<Value> self = std::nullopt) {
    Value v;
    v.kind = Kind::function;
    v.s = std::move(name);
    if (self) v.list = std::make_shared<const List>(List{*self});
    return v;
  }
  static Value module(std::string name) { Value v; v.kind = Kind::module; v.s = std::move(name); return v; }

  bool numeric() const { return kind == Kind::boolean || kind == Kind::integer || kind == Kind::real; }
  bool integral() const { return kind == Kind::boolean || kind == Kind::integer; }
  long long as_int() const { return kind == Kind::boolean ? (b ? 1 : 0) : i; }
  double as_double() const { return kind == Kind::real ? d : static_cast<double>(as_int()); }
};

const char* type_name(const Value& v) {
  switch (v.kind) {
    case Value::Kind::none: return "None";
    case Value::Kind::boolean: return "bool";
    case Value::Kind::integer: return "int";
    case Value::Kind::real: return "float";
    case Value::Kind::string: return "str";
    case Value::Kind::list: return "list";
    case Value::Kind::dict: return "dict";
    case Value::Kind::function: return "function";
    case Value::Kind::module: return "module";
    case Value::Kind::block: return "block";
  }
  return "value";
}

/// A float as Python's repr() writes it: the shortest digits that read back the same, in fixed
/// notation from 1e-4 up to 1e16, with ".0" on a whole number.
std::string python_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*e", precision - 1, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::string text = buf, sign;
  if (text[0] == '-') sign = "-", text.erase(0, 1);
  const std::size_t e = text.find('e');
  const int exponent = std::atoi(text.c_str() + e + 1);
  std::string digits = text.substr(0, e);
  digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
  const int n = static_cast<int>(digits.size());
  if (exponent < -4 || exponent >= 16) {
    char exp[16];
    std::snprintf(exp, sizeof exp, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    return sign + digits.substr(0, 1) + (n > 1 ? "." + digits.substr(1) : "") + exp;
  }
  if (exponent < 0) return sign + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  if (n <= exponent + 1) return sign + digits + std::string(static_cast<std::size_t>(exponent + 1 - n), '0') + ".0";
  return sign + digits.substr(0, static_cast<std::size_t>(exponent + 1)) + "." +
         digits.substr(static_cast<std::size_t>(exponent + 1));
}

std::string repr(const Value& v);

/// str(v), as Python writes it.
std::string str(const Value& v) {
  switch (v.kind) {
    case Value::Kind::none: return "None";
    case Value::Kind::boolean: return v.b ? "True" : "False";
    case Value::Kind::integer: return std::to_string(v.i);
    case Value::Kind::real: return python_float(v.d);
    case Value::Kind::string: return v.s;
    case Value::Kind::list: {
      std::string out = "[";
      for (std::size_t k = 0; k < v.list->size(); ++k) out += (k ? ", " : "") + repr((*v.list)[k]);
      return out + "]";
    }
    case Value::Kind::dict: {
      std::string out = "{";
      for (std::size_t k = 0; k < v.dict->size(); ++k)
        out += (k ? ", " : "") + repr(Value::string((*v.dict)[k].first)) + ": " + repr((*v.dict)[k].second);
      return out + "}";
    }
    case Value::Kind::function: return "<function " + v.s + ">";
    case Value::Kind::module: return "<module " + v.s + ">";
    case Value::Kind::block: return "<block " + (v.node ? v.node->name : std::string()) + ">";
  }
  return "";
}

std::string repr(const Value& v) {
  if (v.kind != Value::Kind::string) return str(v);
  const bool double_quotes = v.s.find('\'') != std::string::npos && v.s.find('"') == std::string::npos;
  const char q = double_quotes ? '"' : '\'';
  std::string out(1, q);
  for (char c : v.s) {
    if (c == '\\' || c == q) out += '\\';
    if (c == '\n') out += "\\n";
    else out += c;
  }
  return out + q;
}

bool truth(const Value& v) {
  switch (v.kind) {
    case Value::Kind::none: return false;
    case Value::Kind::boolean: return v.b;
    case Value::Kind::integer: return v.i != 0;
    case Value::Kind::real: return v.d != 0;
    case Value::Kind::string: return !v.s.empty();
    case Value::Kind::list: return !v.list->empty();
    case Value::Kind::dict: return !v.dict->empty();
    default: return true;
  }
}

const Value* dict_find(const Dict& dict, const std::string& key) {
  for (const auto& [k, v] : dict)
    if (k == key) return &v;
  return nullptr;
}

bool equal(const Value& a, const Value& b) {
  if (a.numeric() && b.numeric()) return a.as_double() == b.as_double() && (!a.integral() || !b.integral() || a.as_int() == b.as_int());
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Value::Kind::none: return true;
    case Value::Kind::string: return a.s == b.s;
    case Value::Kind::list:
      if (a.list->size() != b.list->size()) return false;
      for (std::size_t k = 0; k < a.list->size(); ++k)
        if (!equal((*a.list)[k], (*b.list)[k])) return false;
      return true;
    case Value::Kind::dict:
      if (a.dict->size() != b.dict->size()) return false;
      for (const auto& entry : *a.dict) {
        const Value* other = dict_find(*b.dict, entry.first);
        if (other == nullptr || !equal(entry.second, *other)) return false;
      }
      return true;
    default: return a.s == b.s && a.node == b.node;
  }
}


/// Python's int() of a string: optional blanks and sign, decimal digits; nothing else.
std::optional<long long> parse_int(const std::string& text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  std::size_t k = a;
  if (k < b && (text[k] == '+' || text[k] == '-')) ++k;
  if (k == b) return std::nullopt;
  for (std::size_t j = k; j < b; ++j)
    if (!std::isdigit(static_cast<unsigned char>(text[j]))) return std::nullopt;
  errno = 0;
  const long long x = std::strtoll(text.substr(a, b - a).c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return x;
}

/// Python's float() of a string: a decimal number, inf or nan, blanks around.
std::optional<double> parse_float(const std::string& text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  const std::string t = text.substr(a, b - a);
  if (t.empty()) return std::nullopt;
  std::string lower;
  for (char c : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::size_t s = lower[0] == '+' || lower[0] == '-' ? 1 : 0;
  const std::string word = lower.substr(s);
  if (word == "inf" || word == "infinity") return lower[0] == '-' ? -HUGE_VAL : HUGE_VAL;
  if (word == "nan") return std::nan("");
  for (char c : word)
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.' && c != 'e' && c != '+' && c != '-') return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return std::nullopt;
  return x;
}

/// What xacro makes of a property's text: quotes '...' removed, else an int, a float or a boolean
/// when it reads as one, else the text (a text with '_' stays text).
Value literal(const Value& v) {
  if (v.kind != Value::Kind::string) return v;
  const std::string& s = v.s;
  if (s.size() >= 2 && s.front() == '\'' && s.back() == '\'') return Value::string(s.substr(1, s.size() - 2));
  if (s.find('_') != std::string::npos) return v;
  if (const auto x = parse_int(s)) return Value::integer(*x);
  if (const auto x = parse_float(s)) return Value::real(*x);
  if (s == "true" || s == "True") return Value::boolean(true);
  if (s == "false" || s == "False") return Value::boolean(false);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Expressions: a Python subset, parsed to a tree and evaluated here (never by an interpreter)

constexpr std::size_t max_expression_text = 100'000;
constexpr int max_expression_nesting = 100;
constexpr std::size_t max_string = 16 << 20;                  // one text
constexpr std::size_t max_xacro_computed = std::size_t{256} << 20;  // all texts computed

struct Token {
  enum class Kind { number, string, name, op, end };
  Kind kind = Kind::end;
  std::string text;  // a name, an operator, a string's value
  Value number;
};

struct Expr {
  enum class Kind { literal, name, unary, binary, logic_and, logic_or, logic_not, ternary, compare, call, index, slice,
                    attribute, list, dict };
  Kind kind = Kind::literal;
  Value value;
  std::string op;                       // a name, an operator, an attribute
  std::vector<std::string> ops;         // compare: the operators of the chain; call: keyword names
  std::vector<std::unique_ptr<Expr>> args;
};
using ExprPtr = std::unique_ptr<Expr>;

class Parser {
 public:
  Parser(const std::string& text, const Location& where) : text_(text), where_(where) {
    if (text.size() > max_expression_text)
      fail(where, "", "expected an expression of at most " + std::to_string(max_expression_text) + " characters, found " +
                          std::to_string(text.size()));
    advance();
  }

  ExprPtr parse() {
    if (token_.kind == Token::Kind::end) error("expected an expression, found none");
    ExprPtr e = ternary();
    if (token_.kind != Token::Kind::end) error("unexpected " + describe(token_));
    return e;
  }

 private:
  [[noreturn]] void error(const std::string& message) const {
    fail(where_, "", "in the expression " + quote(text_) + ": " + message);
  }

  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Token::Kind::end: return "the end";
      case Token::Kind::string: return "a string";
      case Token::Kind::number: return "a number";
      default: return quote(t.text);
    }
  }

  void advance() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    token_ = Token{};
    if (at_ >= text_.size()) return;
    const char c = text_[at_];
    const auto is_name_char = [](char x) {
      return std::isalnum(static_cast<unsigned char>(x)) || x == '_' || static_cast<unsigned char>(x) >= 0x80;
    };
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && at_ + 1 < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_ + 1])))) {
      const std::size_t start = at_;
      bool real = false;
      while (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) ++at_;
      if (at_ < text_.size() && text_[at_] == '.') {
        real = true;
        ++at_;
        while (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) ++at_;
      }
      if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
        std::size_t k = at_ + 1;
        if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
        if (k < text_.size() && std::isdigit(static_cast<unsigned char>(text_[k]))) {
          real = true;
          at_ = k;
          while (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) ++at_;
        }
      }
      if (at_ < text_.size() && is_name_char(text_[at_])) error("expected a number, found " + quote(text_.substr(start, at_ + 1 - start)));
      const std::string number = text_.substr(start, at_ - start);
      token_.kind = Token::Kind::number;
      token_.text = number;
      if (real) {
        token_.number = Value::real(std::strtod(number.c_str(), nullptr));
      } else {
        const auto x = parse_int(number);
        if (!x) error("expected an integer within 64 bits, found " + quote(number));
        token_.number = Value::integer(*x);
      }
      return;
    }
    if (is_name_char(c)) {
      const std::size_t start = at_;
      while (at_ < text_.size() && is_name_char(text_[at_])) ++at_;
      token_.kind = Token::Kind::name;
      token_.text = text_.substr(start, at_ - start);
      const bool quote_next = at_ < text_.size() && (text_[at_] == '\'' || text_[at_] == '"');
      if (quote_next && (token_.text == "u" || token_.text == "U")) return advance();  // u'...' is '...'
      if (quote_next && (token_.text == "r" || token_.text == "b" || token_.text == "f"))
        error(outside("a prefixed string literal (" + token_.text + "'...')"));
      return;
    }
    if (c == '\'' || c == '"') {
      if (text_.compare(at_, 3, std::string(3, c)) == 0) error(outside("a triple-quoted string"));
      std::string value;
      ++at_;
      while (true) {
        if (at_ >= text_.size()) error("expected the end of a string, found the end of the expression");
        const char x = text_[at_++];
        if (x == c) break;
        if (x == '\\' && at_ < text_.size()) {
          const char y = text_[at_++];
          switch (y) {
            case 'n': value += '\n'; break;
            case 't': value += '\t'; break;
            case '\\': value += '\\'; break;
            case '\'': value += '\''; break;
            case '"': value += '"'; break;
            default: value += '\\', value += y;
          }
        } else {
          value += x;
        }
      }
      token_.kind = Token::Kind::string;
      token_.text = value;
      return;
    }
    static const char* const ops[] = {"**", "//", "==", "!=", "<=", ">=", "<", ">", "+", "-", "*", "/", "%",
                                      "(",  ")",  "[",  "]",  ",",  ".",  ":", "{", "}", "="};
    for (const char* op : ops)
      if (text_.compare(at_, std::strlen(op), op) == 0) {
        token_.kind = Token::Kind::op;
        token_.text = op;
        at_ += std::strlen(op);
        return;
      }
    error(outside("the character " + quote(std::string(1, c))));
  }

  bool is_op(const char* op) const { return token_.kind == Token::Kind::op && token_.text == op; }
  bool is_word(const char* word) const { return token_.kind == Token::Kind::name && token_.text == word; }
  void expect(const char* op) {
    if (!is_op(op)) error("expected '" + std::string(op) + "', found " + describe(token_));
    advance();
  }

  struct Nest {
    explicit Nest(Parser& p) : p_(p) {
      if (++p_.depth_ > max_expression_nesting)
        p_.error("expected an expression nested at most " + std::to_string(max_expression_nesting) + " deep");
    }
    ~Nest() { --p_.depth_; }
    Parser& p_;
  };

  static ExprPtr make(Expr::Kind kind, std::string op = "") {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->op = std::move(op);
    return e;
  }

  ExprPtr ternary() {
    Nest nest(*this);
    if (is_word("lambda")) error(outside("lambda"));
    ExprPtr e = logic_or();
    if (is_word("if")) {
      advance();
      ExprPtr cond = logic_or();
      if (!is_word("else")) error("expected 'else' in 'x if c else y', found " + describe(token_));
      advance();
      ExprPtr other = ternary();
      ExprPtr t = make(Expr::Kind::ternary);
      t->args.push_back(std::move(cond));
      t->args.push_back(std::move(e));
      t->args.push_back(std::move(other));
      return t;
    }
    if (is_word("for")) error(outside("a comprehension (for)"));
    return e;
  }

  /// `next (word next)*`, left-associative, each `word` a node of `kind`.
  ExprPtr chain_of(const char* word, Expr::Kind kind, ExprPtr (Parser::*next)()) {
    ExprPtr e = (this->*next)();
    while (is_word(word)) {
      advance();
      ExprPtr node = make(kind);
      node->args.push_back(std::move(e));
      node->args.push_back((this->*next)());
      e = std::move(node);
    }
    return e;
  }
  ExprPtr logic_or() { return chain_of("or", Expr::Kind::logic_or, &Parser::logic_and); }
  ExprPtr logic_and() { return chain_of("and", Expr::Kind::logic_and, &Parser::logic_not); }

  ExprPtr logic_not() {
    if (is_word("not")) {
      Nest nest(*this);
      advance();
      ExprPtr n = make(Expr::Kind::logic_not);
      n->args.push_back(logic_not());
      return n;
    }
    return comparison();
  }

  ExprPtr comparison() {
    ExprPtr first = arith();
    ExprPtr c;
    while (true) {
      std::string op;
      if (token_.kind == Token::Kind::op &&
          (token_.text == "<" || token_.text == ">" || token_.text == "==" || token_.text == "!=" || token_.text == "<=" ||
           token_.text == ">=")) {
        op = token_.text;
        advance();
      } else if (is_word("in")) {
        op = "in";
        advance();
      } else if (is_word("not")) {
        advance();
        if (!is_word("in")) error("expected 'in' after 'not', found " + describe(token_));
        op = "not in";
        advance();
      } else if (is_word("is")) {
        advance();
        op = "is";
        if (is_word("not")) op = "is not", advance();
      } else {
        break;
      }
      if (!c) {
        c = make(Expr::Kind::compare);
        c->args.push_back(std::move(first));
      }
      c->ops.push_back(op);
      c->args.push_back(arith());
    }
    return c ? std::move(c) : std::move(first);
  }

  ExprPtr arith() {
    ExprPtr e = term();
    while (is_op("+") || is_op("-")) {
      ExprPtr b = make(Expr::Kind::binary, token_.text);
      advance();
      b->args.push_back(std::move(e));
      b->args.push_back(term());
      e = std::move(b);
    }
    return e;
  }

  ExprPtr term() {
    ExprPtr e = factor();
    while (is_op("*") || is_op("/") || is_op("//") || is_op("%")) {
      ExprPtr b = make(Expr::Kind::binary, token_.text);
      advance();
      b->args.push_back(std::move(e));
      b->args.push_back(factor());
      e = std::move(b);
    }
    return e;
  }

  ExprPtr factor() {
    if (is_op("-") || is_op("+")) {
      Nest nest(*this);
      ExprPtr u = make(Expr::Kind::unary, token_.text);
      advance();
      u->args.push_back(factor());
      return u;
    }
    return power();
  }

  ExprPtr power() {
    ExprPtr base = postfix();
    if (is_op("**")) {
      Nest nest(*this);
      advance();
      ExprPtr p = make(Expr::Kind::binary, "**");
      p->args.push_back(std::move(base));
      p->args.push_back(factor());
      return p;
    }
    return base;
  }

  ExprPtr postfix() {
    ExprPtr e = atom();
    while (true) {
      if (is_op("(")) {
        Nest nest(*this);
        advance();
        ExprPtr call = make(Expr::Kind::call);
        call->args.push_back(std::move(e));
        while (!is_op(")")) {
          if (token_.kind == Token::Kind::name && text_.compare(at_, 1, "=") == 0 && text_.compare(at_, 2, "==") != 0) {
            const std::string keyword = token_.text;
            advance();
            expect("=");
            call->ops.push_back(keyword);
          } else if (!call->ops.empty()) {
            error("expected a keyword argument after a keyword argument");
          }
          if (is_op("*") || is_op("**")) error(outside("argument unpacking (*args)"));
          call->args.push_back(ternary());
          if (!is_op(",")) break;
          advance();
        }
        expect(")");
        e = std::move(call);
      } else if (is_op("[")) {
        Nest nest(*this);
        advance();
        ExprPtr index = make(Expr::Kind::index);
        index->args.push_back(std::move(e));
        if (is_op(":") || (index->args.push_back(ternary()), is_op(":"))) {
          index->kind = Expr::Kind::slice;
          if (index->args.size() == 1) index->args.push_back(nullptr);
          advance();
          index->args.push_back(is_op("]") ? nullptr : ternary());
          if (is_op(":")) error(outside("a slice with a step"));
        }
        expect("]");
        e = std::move(index);
      } else if (is_op(".")) {
        advance();
        if (token_.kind != Token::Kind::name) error("expected a name after '.', found " + describe(token_));
        if (token_.text.compare(0, 2, "__") == 0)
          error("an attribute that starts with '__' (" + quote(token_.text) + ") is refused, as xacro refuses it");
        ExprPtr a = make(Expr::Kind::attribute, token_.text);
        advance();
        a->args.push_back(std::move(e));
        e = std::move(a);
      } else {
        return e;
      }
    }
  }

  ExprPtr atom() {
    Nest nest(*this);
    switch (token_.kind) {
      case Token::Kind::number: {
        ExprPtr e = make(Expr::Kind::literal);
        e->value = token_.number;
        advance();
        return e;
      }
      case Token::Kind::string: {
        std::string value;
        while (token_.kind == Token::Kind::string) value += token_.text, advance();  // 'a' 'b' is 'ab'
        ExprPtr e = make(Expr::Kind::literal);
        e->value = Value::string(value);
        return e;
      }
      case Token::Kind::name: {
        static const char* const refused[] = {"lambda", "for", "import", "yield", "await", "del", "global", "class",
                                              "def", "while", "with", "assert", "async", "nonlocal", "raise", "try",
                                              "return", "pass", "from", "as", "except", "finally", "elif"};
        for (const char* word : refused)
          if (token_.text == word) error(outside("the Python keyword '" + token_.text + "'"));
        if (token_.text == "if" || token_.text == "else" || token_.text == "and" || token_.text == "or" ||
            token_.text == "in" || token_.text == "is" || token_.text == "not")
          error("unexpected " + quote(token_.text));
        ExprPtr e = make(Expr::Kind::literal);
        if (token_.text == "True") e->value = Value::boolean(true);
        else if (token_.text == "False") e->value = Value::boolean(false);
        else if (token_.text == "None") e->value = Value{};
        else e->kind = Expr::Kind::name, e->op = token_.text;
        if (e->kind == Expr::Kind::name && e->op.compare(0, 2, "__") == 0)
          error("a name that starts with '__' (" + quote(e->op) + ") is refused, as xacro refuses it");
        advance();
        return e;
      }
      case Token::Kind::op:
        if (is_op("(")) {
          advance();
          if (is_op(")")) error(outside("a tuple"));
          ExprPtr e = ternary();
          if (is_op(",")) error(outside("a tuple"));
          expect(")");
          return e;
        }
        if (is_op("[")) {
          advance();
          ExprPtr list = make(Expr::Kind::list);
          while (!is_op("]")) {
            list->args.push_back(ternary());
            if (is_word("for")) error(outside("a comprehension (for)"));
            if (!is_op(",")) break;
            advance();
          }
          expect("]");
          return list;
        }
        if (is_op("{")) {
          advance();
          ExprPtr dict = make(Expr::Kind::dict);
          while (!is_op("}")) {
            dict->args.push_back(ternary());
            if (!is_op(":")) error(outside("a set literal"));
            advance();
            dict->args.push_back(ternary());
            if (is_word("for")) error(outside("a comprehension (for)"));
            if (!is_op(",")) break;
            advance();
          }
          expect("}");
          return dict;
        }
        error("unexpected " + describe(token_));
      case Token::Kind::end: error("expected a value, found the end of the expression");
    }
    error("unexpected " + describe(token_));
  }

  const std::string& text_;
  Location where_;
  std::size_t at_ = 0;
  Token token_;
  int depth_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Symbols and macros, scoped as xacro scopes them: a macro's body sees its parameters first,
// then the symbols where it was called

struct Scope {
  struct Entry {
    Value value;
    bool unevaluated = false;  // value is the text, evaluated on first use
  };
  std::map<std::string, Entry> table;
  Scope* parent = nullptr;
  std::vector<std::string> resolving;  // the properties being evaluated, for a cycle's message

  Scope* holder(const std::string& name) {
    for (Scope* s = this; s != nullptr; s = s->parent)
      if (s->table.count(name)) return s;
    return nullptr;
  }
  Scope* top() {
    Scope* s = this;
    while (s->parent != nullptr) s = s->parent;
    return s;
  }
};

struct Macro {
  std::shared_ptr<const Node> body;  // a copy: a macro may outlive the block it was defined in
  std::vector<std::string> params;
  std::map<std::string, std::pair<bool, std::optional<std::string>>> defaults;  // forward (^), default text
};

struct Macros {
  std::map<std::string, std::shared_ptr<const Macro>> table;
  Macros* parent = nullptr;
  const Macro* find(const std::string& name) const {
    for (const Macros* m = this; m != nullptr; m = m->parent)
      if (const auto it = m->table.find(name); it != m->table.end()) return it->second.get();
    return nullptr;
  }
};

bool valid_name(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  static const char* const keywords[] = {"False", "None", "True", "and", "as", "assert", "async", "await", "break",
                                         "class", "continue", "def", "del", "elif", "else", "except", "finally",
                                         "for", "from", "global", "if", "import", "in", "is", "lambda", "nonlocal",
                                         "not", "or", "pass", "raise", "return", "try", "while", "with", "yield"};
  for (const char* k : keywords)
    if (name == k) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || static_cast<unsigned char>(c) >= 0x80;
  });
}

/// One parameter of a macro's `params`: the name, whether it forwards (^), its default text, and
/// the rest of the list (xacro's parse_macro_arg).
struct Param {
  std::string name;
  bool has_default = false, forward = false;
  std::optional<std::string> value;
  std::string rest;
};

Param parse_param(const std::string& s) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  Param p;
  std::size_t k = 0;
  while (k < s.size() && space(s[k])) ++k;
  const std::size_t name_at = k;
  while (k < s.size() && !space(s[k]) && s[k] != ':' && s[k] != '=') ++k;
  p.name = s.substr(name_at, k - name_at);
  std::size_t j = k;
  while (j < s.size() && space(s[j])) ++j;
  std::size_t after = std::string::npos;
  if (s.compare(j, 2, ":=") == 0) after = j + 2;
  else if (j < s.size() && s[j] == '=') after = j + 1;
  if (after == std::string::npos) {  // no default: the name ends at a blank
    while (k < s.size() && !space(s[k])) ++k;
    p.name = s.substr(name_at, k - name_at);
    while (k < s.size() && space(s[k])) ++k;
    p.rest = s.substr(k);
    return p;
  }
  p.has_default = true;
  k = after;
  if (s.compare(k, 2, "^|") == 0) p.forward = true, k += 2;
  else if (k < s.size() && s[k] == '^') p.forward = true, k += 1;
  const std::size_t value_at = k;
  bool done = false;
  for (const char* open : {"${", "$("}) {
    if (done || s.compare(k, 2, open) != 0) continue;
    const std::size_t close = s.find(open[1] == '{' ? '}' : ')', k);
    if (close != std::string::npos && (close + 1 == s.size() || space(s[close + 1]))) k = close + 1, done = true;
  }
  while (!done && k < s.size() && !space(s[k])) {
    if (s[k] == '\'' || s[k] == '"') {
      const std::size_t close = s.find(s[k], k + 1);
      k = close == std::string::npos ? s.size() : close + 1;
    } else {
      ++k;
    }
  }
  if (k > value_at) p.value = s.substr(value_at, k - value_at);
  while (k < s.size() && space(s[k])) ++k;
  p.rest = s.substr(k);
  return p;
}

// ---------------------------------------------------------------------------------------------
// The expander

class Expander {
 public:
  Expander(const std::string& path, const LoadOptions& options) {
    files_.push_back(path);
    for (const std::string& a : options.xacro_args) {
      const std::size_t sep = a.find(":=");
      if (sep == std::string::npos || sep == 0)
        fail({"--xacro-arg"}, "", "expected NAME:=VALUE, found " + quote(a));
      args_[a.substr(0, sep)] = a.substr(sep + 2);
    }
    for (const std::string& p : options.package_paths) {
      const std::size_t sep = p.find('=');
      if (sep == std::string::npos || sep == 0 || sep + 1 == p.size())
        fail({"--package-path"}, "", "expected PKG=DIR, found " + quote(p));
      packages_.emplace_back(p.substr(0, sep), p.substr(sep + 1));
    }
  }

  Node expand(const std::string& text) {
    const Node& root = parse(files_.back(), text);
    Node out;
    out.name = root.name;
    out.where = root.where;
    if (const std::string* ns = root.attribute("xacro:targetNamespace")) out.set_attribute("xmlns", *ns);
    eval_attributes(root, globals_, out);
    eval_children(root.children, globals_, macros_, out.children, &out);
    return out;
  }

 private:
  // --- Files

  /// A file's identity: its path with links and '..' resolved (so that a file read again under
  /// another spelling is read once), or the path as given.
  static std::string canonical(const std::string& path) {
    char* real = ::realpath(path.c_str(), nullptr);
    if (real == nullptr) return path;
    const std::string out = real;
    std::free(real);
    return out;
  }

  /// The tree of the file `path`, parsed once however often it is included.
  const Node& parse(const std::string& path, const std::string& text) {
    const std::string key = canonical(path);
    if (const auto it = trees_.find(key); it != trees_.end()) return *it->second;
    const XmlDocument document(path, text);
    if (document.root() == nullptr) fail({path}, "", "empty file: expected an XML element");
    return *(trees_[key] = std::make_unique<Node>(convert(document, document.root())));
  }

  std::string directory() const {
    const std::string& file = files_.back();
    const std::size_t slash = file.rfind('/');
    return slash == std::string::npos ? "." : file.substr(0, slash);
  }

  std::string resolve_path(const std::string& name) const {
    return !name.empty() && name[0] == '/' ? name : directory() + "/" + name;
  }

  static bool is_directory(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
  }

  /// $(find) gives an absolute path, as ROS's does, so that an include relative to it stays so.
  static std::string absolute(const std::string& dir) {
    if (!dir.empty() && dir[0] == '/') return dir;
    char buf[4096];
    if (::getcwd(buf, sizeof buf) == nullptr) return dir;
    return std::string(buf) + "/" + dir;
  }

  static std::string package_name(const std::string& dir) {
    std::string text;
    if (read_input_file(dir + "/package.xml", false, text)) return "";
    const std::size_t a = text.find("<name>"), b = text.find("</name>");
    if (a == std::string::npos || b == std::string::npos || b < a) return "";
    std::string name = text.substr(a + 6, b - a - 6);
    name.erase(0, name.find_first_not_of(" \t\r\n"));
    name.erase(name.find_last_not_of(" \t\r\n") + 1);
    return name;
  }

  /// $(find PKG): --package-path first, then ROS_PACKAGE_PATH (each entry a package or a folder
  /// of packages), then AMENT_PREFIX_PATH (PREFIX/share/PKG), then the folders above the file.
  std::string find_package(const std::string& package, const Location& where) const {
    for (const auto& [name, dir] : packages_)
      if (name == package) return absolute(dir);
    const auto entries = [](const char* variable) {
      std::vector<std::string> out;
      const char* value = std::getenv(variable);
      if (value == nullptr) return out;
      std::string text = value;
      for (std::size_t a = 0; a <= text.size();) {
        std::size_t b = text.find(':', a);
        if (b == std::string::npos) b = text.size();
        if (b > a) out.push_back(text.substr(a, b - a));
        a = b + 1;
      }
      return out;
    };
    for (const std::string& entry : entries("ROS_PACKAGE_PATH")) {
      if (package_name(entry) == package) return absolute(entry);
      if (is_directory(entry + "/" + package)) return absolute(entry + "/" + package);
    }
    for (const std::string& prefix : entries("AMENT_PREFIX_PATH"))
      if (is_directory(prefix + "/share/" + package)) return absolute(prefix + "/share/" + package);
    // Last, the package the file itself lies in, as a vendor's repository is cloned: the folders
    // above the file read first, the nearest one whose package.xml names PKG or that is named PKG.
    std::string dir = absolute(files_.front());
    for (std::size_t slash = dir.rfind('/'); slash != std::string::npos && slash > 0; slash = dir.rfind('/')) {
      dir.erase(slash);
      if (dir.substr(dir.rfind('/') + 1) == package || package_name(dir) == package) return dir;
    }
    fail(where, "$(find " + package + ")",
         "no package " + quote(package) + " found (give --package-path " + package +
             "=DIR, or set ROS_PACKAGE_PATH; no folder above the file is the package either)");
  }

  // --- Bounds

  static long size(const Node& node) {
    long n = 1;
    for (const Node& child : node.children) n += size(child);
    return n;
  }

  void step(const Location& where, long count = 1) {
    if ((steps_ += count) > max_xacro_steps)
      fail(where, "", "expected an expansion of at most " + std::to_string(max_xacro_steps) +
                          " steps, found more (a macro that calls itself without end?)");
  }

  // --- Text: ${expr}, $(extension), $${ and $$( escapes

  Value eval_text(const std::string& text, Scope& symbols, const Location& where) {
    step(where);
    std::vector<Value> pieces;
    std::size_t k = 0;
    while (k < text.size()) {
      if (text[k] != '$') {
        const std::size_t next = text.find('$', k);
        const std::size_t end = next == std::string::npos ? text.size() : next;
        pieces.push_back(Value::string(text.substr(k, end - k)));
        k = end;
        continue;
      }
      std::size_t run = k;
      while (run < text.size() && text[run] == '$') ++run;
      if (run - k >= 2 && run < text.size() && (text[run] == '{' || text[run] == '(')) {  // $${ is ${ as text
        pieces.push_back(Value::string(text.substr(k + 1, run + 1 - (k + 1))));
        k = run + 1;
        continue;
      }
      if (k + 1 < text.size() && (text[k + 1] == '{' || text[k + 1] == '(')) {
        const char close = text[k + 1] == '{' ? '}' : ')';
        const std::size_t end = text.find(close, k + 2);
        if (end == std::string::npos)
          fail(where, "", "in " + quote(text) + ": expected '" + std::string(1, close) + "' to close '$" +
                              std::string(1, text[k + 1]) + "', found none");
        const std::string inner = text.substr(k + 2, end - k - 2);
        pieces.push_back(close == '}' ? eval_expression(inner, symbols, where) : eval_extension(inner, symbols, where));
        k = end + 1;
        continue;
      }
      if (k + 1 < text.size() && text[k + 1] == '$')
        fail(where, "", "in " + quote(text) + ": expected '$$' before '{' or '(', found " + quote(text.substr(k, 3)));
      // a lone '$' and what follows it up to the next '$'
      const std::size_t next = text.find('$', k + 1);
      const std::size_t end = next == std::string::npos ? text.size() : next;
      pieces.push_back(Value::string(text.substr(k, end - k)));
      k = end;
    }
    if (pieces.size() == 1) return pieces[0];
    std::string joined;
    for (const Value& p : pieces) {
      joined += str(p);
      if (joined.size() > max_string) fail(where, "", "expected a text of at most 16 MiB, found more");
    }
    return made(Value::string(joined), where);
  }

  std::string eval_string(const std::string& text, Scope& symbols, const Location& where) {
    return str(eval_text(text, symbols, where));
  }

  Value eval_expression(const std::string& inner, Scope& symbols, const Location& where) {
    const std::string code = eval_string(inner, symbols, where);
    const ExprPtr e = Parser(code, where).parse();
    return eval(*e, symbols, where, code);
  }

  Value eval_extension(const std::string& inner, Scope& symbols, const Location& where) {
    const std::string text = eval_string(inner, symbols, where);
    std::size_t a = text.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) fail(where, "$()", "expected a command in $(...), found none");
    std::size_t b = text.find_first_of(" \t\r\n", a);
    const std::string command = text.substr(a, b == std::string::npos ? std::string::npos : b - a);
    std::string rest = b == std::string::npos ? "" : text.substr(b);
    rest.erase(0, rest.find_first_not_of(" \t\r\n"));
    rest.erase(rest.find_last_not_of(" \t\r\n") + 1);
    std::vector<std::string> words;
    for (std::size_t k = 0; k < rest.size();) {
      const std::size_t e = rest.find_first_of(" \t\r\n", k);
      const std::string w = rest.substr(k, e == std::string::npos ? std::string::npos : e - k);
      if (!w.empty()) words.push_back(w);
      if (e == std::string::npos) break;
      k = e + 1;
    }
    const std::string field = "$(" + command + ")";
    if (command == "arg") {
      if (words.size() != 1) fail(where, field, "expected $(arg NAME), found " + quote("$(" + text + ")"));
      const auto it = args_.find(words[0]);
      if (it == args_.end())
        fail(where, field, "the argument " + quote(words[0]) + " is not defined (declare it with <xacro:arg name=\"" +
                               words[0] + "\" default=\"...\"/>, or give --xacro-arg " + words[0] + ":=VALUE)");
      return Value::string(it->second);
    }
    if (command == "find") {
      if (words.size() != 1) fail(where, field, "expected $(find PKG), found " + quote("$(" + text + ")"));
      return Value::string(find_package(words[0], where));
    }
    if (command == "env" || command == "optenv") {
      if (words.empty() || (command == "env" && words.size() != 1))
        fail(where, field, "expected $(" + command + " NAME" + (command == "env" ? "" : " [DEFAULT]") + "), found " +
                               quote("$(" + text + ")"));
      if (const char* value = std::getenv(words[0].c_str())) return Value::string(value);
      if (command == "env") fail(where, field, "the environment variable " + quote(words[0]) + " is not set");
      const std::size_t after = rest.find_first_of(" \t\r\n");
      std::string fallback = after == std::string::npos ? "" : rest.substr(after);
      fallback.erase(0, fallback.find_first_not_of(" \t\r\n"));
      return Value::string(fallback);
    }
    if (command == "eval") {
      Scope empty;
      const ExprPtr e = Parser(rest, where).parse();
      return Value::string(str(eval(*e, empty, where, rest)));
    }
    if (command == "dirname") return Value::string(absolute(directory()));
    if (command == "cwd") {
      char buf[4096];
      if (::getcwd(buf, sizeof buf) == nullptr) fail(where, field, "the current directory cannot be told");
      return Value::string(buf);
    }
    fail(where, field, outside("the substitution $(" + command + " ...)"));
  }

  // --- Expressions

  Value lookup(const std::string& name, Scope& symbols, const Location& where) {
    if (Scope* holder = symbols.holder(name)) {
      Scope::Entry& entry = holder->table[name];
      if (entry.unevaluated) {
        if (std::find(holder->resolving.begin(), holder->resolving.end(), name) != holder->resolving.end()) {
          std::string chain;
          for (const std::string& n : holder->resolving) chain += n + " -> ";
          fail(where, "", "the property " + quote(name) + " is defined in terms of itself: " + chain + name);
        }
        if (++resolve_depth_ > 200) fail(where, "", "expected properties defined in terms of others at most 200 deep");
        holder->resolving.push_back(name);
        const std::string text = entry.value.s;
        Value v = literal(eval_text(text, *holder, where));
        holder->resolving.pop_back();
        --resolve_depth_;
        Scope::Entry& again = holder->table[name];
        again.value = v;
        again.unevaluated = false;
      }
      return holder->table[name].value;
    }
    static const char* const math[] = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
                                       "sqrt", "exp", "log", "log10", "log2", "fabs", "pow", "floor", "ceil",
                                       "radians", "degrees", "hypot", "fmod", "copysign", "trunc", "isnan", "isinf"};
    for (const char* f : math)
      if (name == f) return Value::function(std::string("math.") + f);
    static const char* const builtins[] = {"abs", "min", "max", "round", "int", "float", "str", "bool", "len", "list",
                                           "dict", "sum", "sorted"};
    for (const char* f : builtins)
      if (name == f) return Value::function(f);
    if (name == "pi") return Value::real(M_PI);
    if (name == "e") return Value::real(M_E);
    if (name == "tau") return Value::real(2 * M_PI);
    if (name == "inf") return Value::real(HUGE_VAL);
    if (name == "nan") return Value::real(std::nan(""));
    if (name == "math" || name == "xacro" || name == "python") return Value::module(name);
    if (name == "load_yaml") return Value::function("xacro.load_yaml");
    fail(where, "", "name " + quote(name) + " is not defined (no property, macro parameter or function of that name)");
  }

  Value eval(const Expr& e, Scope& symbols, const Location& where, const std::string& code) {
    step(where);
    const auto error = [&](const std::string& message) -> Value {
      fail(where, "", "in the expression " + quote(code) + ": " + message);
    };
    switch (e.kind) {
      case Expr::Kind::literal: return e.value;
      case Expr::Kind::name: return lookup(e.op, symbols, where);
      case Expr::Kind::logic_and: {
        Value a = eval(*e.args[0], symbols, where, code);
        return truth(a) ? eval(*e.args[1], symbols, where, code) : a;
      }
      case Expr::Kind::logic_or: {
        Value a = eval(*e.args[0], symbols, where, code);
        return truth(a) ? a : eval(*e.args[1], symbols, where, code);
      }
      case Expr::Kind::logic_not: return Value::boolean(!truth(eval(*e.args[0], symbols, where, code)));
      case Expr::Kind::ternary:
        return truth(eval(*e.args[0], symbols, where, code)) ? eval(*e.args[1], symbols, where, code)
                                                           : eval(*e.args[2], symbols, where, code);
      case Expr::Kind::unary: {
        const Value a = eval(*e.args[0], symbols, where, code);
        if (!a.numeric()) return error("expected a number after unary '" + e.op + "', found a " + type_name(a));
        if (e.op == "+") return a.integral() ? Value::integer(a.as_int()) : a;
        if (a.integral()) {
          if (a.as_int() == LLONG_MIN) return error("an integer beyond 64 bits");
          return Value::integer(-a.as_int());
        }
        return Value::real(-a.d);
      }
      case Expr::Kind::binary:
        return made(binary(e.op, eval(*e.args[0], symbols, where, code), eval(*e.args[1], symbols, where, code), error),
                    where);
      case Expr::Kind::compare: {
        Value left = eval(*e.args[0], symbols, where, code);
        for (std::size_t k = 0; k < e.ops.size(); ++k) {
          Value right = eval(*e.args[k + 1], symbols, where, code);
          if (!compare(e.ops[k], left, right, error)) return Value::boolean(false);
          left = std::move(right);
        }
        return Value::boolean(true);
      }
      case Expr::Kind::list: {
        List items;
        for (const ExprPtr& a : e.args) items.push_back(eval(*a, symbols, where, code));
        return Value::of_list(std::move(items));
      }
      case Expr::Kind::dict: {
        Dict items;
        for (std::size_t k = 0; k + 1 < e.args.size(); k += 2) {
          const Value key = eval(*e.args[k], symbols, where, code);
          if (key.kind != Value::Kind::string) return error(outside("a dict key that is not a string"));
          set_key(items, key.s, eval(*e.args[k + 1], symbols, where, code));
        }
        return Value::of_dict(std::move(items));
      }
      case Expr::Kind::index: {
        const Value obj = eval(*e.args[0], symbols, where, code);
        const Value key = eval(*e.args[1], symbols, where, code);
        return index(obj, key, error);
      }
      case Expr::Kind::slice: {
        const Value obj = eval(*e.args[0], symbols, where, code);
        if (obj.kind != Value::Kind::list && obj.kind != Value::Kind::string)
          return error("expected a list or a string to slice, found a " + std::string(type_name(obj)));
        const long long n = static_cast<long long>(obj.kind == Value::Kind::list ? obj.list->size() : obj.s.size());
        const auto bound = [&](const ExprPtr& x, long long fallback) {
          if (!x) return fallback;
          const Value v = eval(*x, symbols, where, code);
          if (!v.integral()) error("expected an integer slice bound, found a " + std::string(type_name(v)));
          long long k = v.as_int();
          if (k < 0) k += n;
          return std::clamp(k, 0LL, n);
        };
        const long long a = bound(e.args[1], 0), b = std::max(a, bound(e.args[2], n));
        if (obj.kind == Value::Kind::string)
          return Value::string(obj.s.substr(static_cast<std::size_t>(a), static_cast<std::size_t>(b - a)));
        return Value::of_list(List(obj.list->begin() + a, obj.list->begin() + b));
      }
      case Expr::Kind::attribute: {
        const Value obj = eval(*e.args[0], symbols, where, code);
        return attribute(obj, e.op, error);
      }
      case Expr::Kind::call: {
        const Value f = eval(*e.args[0], symbols, where, code);
        if (f.kind != Value::Kind::function) return error("a " + std::string(type_name(f)) + " is not a function to call");
        List positional;
        Dict keywords;
        const std::size_t n_positional = e.args.size() - 1 - e.ops.size();
        for (std::size_t k = 1; k < e.args.size(); ++k) {
          Value v = eval(*e.args[k], symbols, where, code);
          if (k - 1 < n_positional) positional.push_back(std::move(v));
          else set_key(keywords, e.ops[k - 1 - n_positional], std::move(v));
        }
        return made(call(f, positional, keywords, where, error), where);
      }
    }
    return error("cannot evaluate it");
  }

  /// A value computed: the text it holds counts against the budget of all text computed (each text
  /// is bounded, and so are the texts together, held in properties or not).
  Value made(Value v, const Location& where) {
    const std::size_t size = v.kind == Value::Kind::string ? v.s.size() : v.kind == Value::Kind::list ? v.list->size() * 8 : 0;
    if ((computed_ += size) > max_xacro_computed)
      fail(where, "", "expected at most " + std::to_string(max_xacro_computed >> 20) + " MiB of text computed by expressions, found more");
    return v;
  }

  static void set_key(Dict& dict, const std::string& key, Value value) {
    for (auto& [k, v] : dict)
      if (k == key) {
        v = std::move(value);
        return;
      }
    dict.emplace_back(key, std::move(value));
  }

  template <class Error>
  static Value binary(const std::string& op, const Value& a, const Value& b, const Error& error) {
    if (a.numeric() && b.numeric()) {
      if (a.integral() && b.integral() && op != "/") {
        const long long x = a.as_int(), y = b.as_int();
        long long r = 0;
        if (op == "+" && !__builtin_add_overflow(x, y, &r)) return Value::integer(r);
        if (op == "-" && !__builtin_sub_overflow(x, y, &r)) return Value::integer(r);
        if (op == "*" && !__builtin_mul_overflow(x, y, &r)) return Value::integer(r);
        if (op == "//" || op == "%") {
          if (y == 0) return error("division by zero");
          if (x == LLONG_MIN && y == -1) return error("an integer beyond 64 bits");
          long long q = x / y, m = x % y;
          if (m != 0 && ((m < 0) != (y < 0))) q -= 1, m += y;
          return Value::integer(op == "//" ? q : m);
        }
        if (op == "**" && y >= 0) {  // by squaring, every product checked
          long long p = 1, base = x;
          bool overflow = false;
          for (long long k = y; k > 0 && !overflow;) {
            if (k & 1) overflow = __builtin_mul_overflow(p, base, &p);
            k >>= 1;
            if (k > 0 && !overflow) overflow = __builtin_mul_overflow(base, base, &base);
          }
          if (overflow) return error("an integer beyond 64 bits");
          return Value::integer(p);
        }
        if (op != "**") return error("an integer beyond 64 bits");
      }
      const double x = a.as_double(), y = b.as_double();
      if (op == "+") return Value::real(x + y);
      if (op == "-") return Value::real(x - y);
      if (op == "*") return Value::real(x * y);
      if (op == "/") {
        if (y == 0) return error("division by zero");
        return Value::real(x / y);
      }
      if (op == "//" || op == "%") {
        if (y == 0) return error("division by zero");
        const double m = std::fmod(x, y);
        const double mod = (m != 0 && ((m < 0) != (y < 0))) ? m + y : m;
        return Value::real(op == "%" ? mod : std::floor(x / y));
      }
      if (op == "**") {
        if (x == 0 && y < 0) return error("0 raised to a negative power");
        const double r = std::pow(x, y);
        if (std::isnan(r) && !std::isnan(x) && !std::isnan(y)) return error("a negative number raised to a fractional power");
        return Value::real(r);
      }
    }
    if (op == "+" && a.kind == Value::Kind::string && b.kind == Value::Kind::string) {
      if (a.s.size() + b.s.size() > max_string) return error("expected a text of at most 16 MiB, found more");
      return Value::string(a.s + b.s);
    }
    if (op == "+" && a.kind == Value::Kind::list && b.kind == Value::Kind::list) {
      List items = *a.list;
      items.insert(items.end(), b.list->begin(), b.list->end());
      return Value::of_list(std::move(items));
    }
    if (op == "*" && ((a.kind == Value::Kind::string && b.integral()) || (b.kind == Value::Kind::string && a.integral()))) {
      const std::string& s = a.kind == Value::Kind::string ? a.s : b.s;
      const long long n = std::max(0LL, a.kind == Value::Kind::string ? b.as_int() : a.as_int());
      if (!s.empty() && static_cast<unsigned long long>(n) > max_string / s.size())
        return error("expected a text of at most 16 MiB, found more");
      std::string out;
      for (long long k = 0; k < n; ++k) out += s;
      return Value::string(out);
    }
    if (op == "%" && a.kind == Value::Kind::string) return error(outside("string formatting with '%'"));
    return error("cannot apply '" + op + "' to a " + type_name(a) + " and a " + type_name(b));
  }

  template <class Error>
  static bool compare(const std::string& op, const Value& a, const Value& b, const Error& error) {
    if (op == "==") return equal(a, b);
    if (op == "!=") return !equal(a, b);
    if (op == "is") return a.kind == b.kind && equal(a, b);
    if (op == "is not") return !(a.kind == b.kind && equal(a, b));
    if (op == "in" || op == "not in") {
      bool found = false;
      if (b.kind == Value::Kind::string) {
        if (a.kind != Value::Kind::string) error("'in <string>' needs a string on the left, found a " + std::string(type_name(a)));
        found = b.s.find(a.s) != std::string::npos;
      } else if (b.kind == Value::Kind::list) {
        found = std::any_of(b.list->begin(), b.list->end(), [&](const Value& x) { return equal(x, a); });
      } else if (b.kind == Value::Kind::dict) {
        found = a.kind == Value::Kind::string && dict_find(*b.dict, a.s) != nullptr;
      } else {
        error("'in' needs a string, a list or a dict on the right, found a " + std::string(type_name(b)));
      }
      return op == "in" ? found : !found;
    }
    int order = 0;
    if (a.numeric() && b.numeric()) {
      const double x = a.as_double(), y = b.as_double();
      order = x < y ? -1 : (x > y ? 1 : 0);
      if (std::isnan(x) || std::isnan(y)) return false;
    } else if (a.kind == Value::Kind::string && b.kind == Value::Kind::string) {
      order = a.s.compare(b.s);
    } else {
      error("cannot order a " + std::string(type_name(a)) + " and a " + type_name(b) + " with '" + op + "'");
    }
    if (op == "<") return order < 0;
    if (op == ">") return order > 0;
    if (op == "<=") return order <= 0;
    return order >= 0;
  }

  template <class Error>
  static Value index(const Value& obj, const Value& key, const Error& error) {
    if (obj.kind == Value::Kind::dict) {
      if (key.kind != Value::Kind::string) return error("expected a string key, found a " + std::string(type_name(key)));
      if (const Value* v = dict_find(*obj.dict, key.s)) return *v;
      std::string keys;
      for (const auto& [k, v] : *obj.dict) keys += (keys.empty() ? "" : ", ") + k;
      return error("no key " + quote(key.s) + " (the keys: " + keys + ")");
    }
    if (obj.kind == Value::Kind::list || obj.kind == Value::Kind::string) {
      if (!key.integral()) return error("expected an integer index, found a " + std::string(type_name(key)));
      const long long n = static_cast<long long>(obj.kind == Value::Kind::list ? obj.list->size() : obj.s.size());
      long long k = key.as_int();
      if (k < 0) k += n;
      if (k < 0 || k >= n) return error("index " + std::to_string(key.as_int()) + " out of range (size " + std::to_string(n) + ")");
      if (obj.kind == Value::Kind::string) return Value::string(obj.s.substr(static_cast<std::size_t>(k), 1));
      return (*obj.list)[static_cast<std::size_t>(k)];
    }
    return error("a " + std::string(type_name(obj)) + " cannot be indexed");
  }

  template <class Error>
  static Value attribute(const Value& obj, const std::string& name, const Error& error) {
    if (obj.kind == Value::Kind::module) {
      if (obj.s == "math") {
        if (name == "pi") return Value::real(M_PI);
        if (name == "e") return Value::real(M_E);
        if (name == "tau") return Value::real(2 * M_PI);
        if (name == "inf") return Value::real(HUGE_VAL);
        if (name == "nan") return Value::real(std::nan(""));
        return Value::function("math." + name);
      }
      if (obj.s == "python") return Value::function(name);
      return Value::function("xacro." + name);
    }
    if (obj.kind == Value::Kind::dict) {
      if (const Value* v = dict_find(*obj.dict, name)) return *v;
      if (name == "get" || name == "keys" || name == "values" || name == "items") return Value::function("dict." + name, obj);
      return error("the dict has no key " + quote(name));
    }
    if (obj.kind == Value::Kind::string) return Value::function("str." + name, obj);
    return error("a " + std::string(type_name(obj)) + " has no attribute " + quote(name));
  }

  template <class Error>
  Value call(const Value& f, const List& args, const Dict& keywords, const Location& where, const Error& error) {
    const std::string& name = f.s;
    const auto need = [&](std::size_t lo, std::size_t hi) {
      if (args.size() < lo || args.size() > hi || (!keywords.empty() && name != "dict"))
        error(name + "() takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
              " arguments, found " + std::to_string(args.size() + keywords.size()));
    };
    const auto number = [&](std::size_t k) {
      if (!args[k].numeric()) error(name + "() needs a number, found a " + std::string(type_name(args[k])));
      return args[k].as_double();
    };
    const auto text = [&](std::size_t k) -> const std::string& {
      if (args[k].kind != Value::Kind::string) error(name + "() needs a string, found a " + std::string(type_name(args[k])));
      return args[k].s;
    };
    if (name.compare(0, 5, "math.") == 0) {
      const std::string m = name.substr(5);
      using F = double (*)(double);
      static const std::map<std::string, F> unary = {
          {"sin", [](double x) { return std::sin(x); }},     {"cos", [](double x) { return std::cos(x); }},
          {"tan", [](double x) { return std::tan(x); }},     {"asin", [](double x) { return std::asin(x); }},
          {"acos", [](double x) { return std::acos(x); }},   {"atan", [](double x) { return std::atan(x); }},
          {"sinh", [](double x) { return std::sinh(x); }},   {"cosh", [](double x) { return std::cosh(x); }},
          {"tanh", [](double x) { return std::tanh(x); }},   {"sqrt", [](double x) { return std::sqrt(x); }},
          {"exp", [](double x) { return std::exp(x); }},     {"log10", [](double x) { return std::log10(x); }},
          {"log2", [](double x) { return std::log2(x); }},   {"fabs", [](double x) { return std::fabs(x); }},
          {"radians", [](double x) { return x * M_PI / 180; }}, {"degrees", [](double x) { return x * 180 / M_PI; }}};
      if (const auto it = unary.find(m); it != unary.end()) {
        need(1, 1);
        const double x = number(0);
        if ((m == "sqrt" && x < 0) || ((m == "asin" || m == "acos") && std::fabs(x) > 1) ||
            ((m == "log10" || m == "log2") && x <= 0))
          error("math domain error: " + m + "(" + python_float(x) + ")");
        return Value::real(it->second(x));
      }
      if (m == "log") {
        need(1, 2);
        const double x = number(0);
        if (x <= 0 || (args.size() == 2 && (number(1) <= 0 || number(1) == 1)))
          error("math domain error: log(" + python_float(x) + ")");
        return Value::real(args.size() == 2 ? std::log(x) / std::log(number(1)) : std::log(x));
      }
      if (m == "floor" || m == "ceil" || m == "trunc") {
        need(1, 1);
        if (args[0].integral()) return Value::integer(args[0].as_int());
        const double x = number(0);
        const double r = m == "floor" ? std::floor(x) : m == "ceil" ? std::ceil(x) : std::trunc(x);
        if (!(std::fabs(r) < 9.2e18)) error(m + "() of " + python_float(x) + ": not an integer within 64 bits");
        return Value::integer(static_cast<long long>(r));
      }
      if (m == "atan2" || m == "pow" || m == "hypot" || m == "fmod" || m == "copysign") {
        need(2, 2);
        const double x = number(0), y = number(1);
        if (m == "atan2") return Value::real(std::atan2(x, y));
        if (m == "hypot") return Value::real(std::hypot(x, y));
        if (m == "copysign") return Value::real(std::copysign(x, y));
        if (m == "fmod") {
          if (y == 0) error("math domain error: fmod(x, 0)");
          return Value::real(std::fmod(x, y));
        }
        const double r = std::pow(x, y);
        if ((x == 0 && y < 0) || (std::isnan(r) && !std::isnan(x) && !std::isnan(y)))
          error("math domain error: pow(" + python_float(x) + ", " + python_float(y) + ")");
        return Value::real(r);
      }
      if (m == "isnan" || m == "isinf") {
        need(1, 1);
        return Value::boolean(m == "isnan" ? std::isnan(number(0)) : std::isinf(number(0)));
      }
      error(outside("the function math." + m));
    }
    if (name == "abs") {
      need(1, 1);
      if (args[0].integral()) {
        if (args[0].as_int() == LLONG_MIN) error("an integer beyond 64 bits");
        return Value::integer(std::llabs(args[0].as_int()));
      }
      return Value::real(std::fabs(number(0)));
    }
    if (name == "min" || name == "max" || name == "sum" || name == "sorted") {
      const List& items = args.size() == 1 && args[0].kind == Value::Kind::list ? *args[0].list : args;
      if (name == "sorted" && !(args.size() == 1 && args[0].kind == Value::Kind::list)) error("sorted() needs a list");
      if (!keywords.empty()) error(outside(name + "() with keyword arguments"));
      if (name == "sum") {
        Value total = Value::integer(0);
        for (const Value& x : items) total = binary("+", total, x, error);
        return total;
      }
      if (name == "sorted") {
        List sorted = items;
        std::stable_sort(sorted.begin(), sorted.end(), [&](const Value& a, const Value& b) { return compare("<", a, b, error); });
        return Value::of_list(std::move(sorted));
      }
      if (items.empty()) error(name + "() of nothing");
      Value best = items[0];
      for (const Value& x : items)
        if (compare(name == "min" ? "<" : ">", x, best, error)) best = x;
      return best;
    }
    if (name == "round") {
      need(1, 2);
      const double x = number(0);
      if (args.size() == 1) {
        const double r = std::nearbyint(x);  // halves to even, as Python rounds
        if (!(std::fabs(r) < 9.2e18)) error("round() of " + python_float(x) + ": not an integer within 64 bits");
        return Value::integer(static_cast<long long>(r));
      }
      if (!args[1].integral()) error("round() needs an integer number of digits");
      const double scale = std::pow(10.0, static_cast<double>(args[1].as_int()));
      return Value::real(std::nearbyint(x * scale) / scale);
    }
    if (name == "int") {
      need(1, 1);
      if (args[0].kind == Value::Kind::string) {
        if (const auto x = parse_int(args[0].s)) return Value::integer(*x);
        error("int() of " + quote(args[0].s) + ": not an integer");
      }
      const double x = number(0);
      if (args[0].integral()) return Value::integer(args[0].as_int());
      if (!(std::fabs(x) < 9.2e18)) error("int() of " + python_float(x) + ": not an integer within 64 bits");
      return Value::integer(static_cast<long long>(std::trunc(x)));
    }
    if (name == "float") {
      need(1, 1);
      if (args[0].kind == Value::Kind::string) {
        if (const auto x = parse_float(args[0].s)) return Value::real(*x);
        error("float() of " + quote(args[0].s) + ": not a number");
      }
      return Value::real(number(0));
    }
    if (name == "str") {
      need(0, 1);
      return Value::string(args.empty() ? "" : str(args[0]));
    }
    if (name == "bool") {
      need(0, 1);
      return Value::boolean(!args.empty() && truth(args[0]));
    }
    if (name == "len") {
      need(1, 1);
      const Value& x = args[0];
      if (x.kind == Value::Kind::string) return Value::integer(static_cast<long long>(x.s.size()));
      if (x.kind == Value::Kind::list) return Value::integer(static_cast<long long>(x.list->size()));
      if (x.kind == Value::Kind::dict) return Value::integer(static_cast<long long>(x.dict->size()));
      error("len() of a " + std::string(type_name(x)));
    }
    if (name == "list") {
      need(0, 1);
      if (args.empty()) return Value::of_list({});
      if (args[0].kind == Value::Kind::list) return args[0];
      if (args[0].kind == Value::Kind::dict) {
        List keys;
        for (const auto& [k, v] : *args[0].dict) keys.push_back(Value::string(k));
        return Value::of_list(std::move(keys));
      }
      error("list() of a " + std::string(type_name(args[0])));
    }
    if (name == "dict") {
      if (args.size() > 1 || (args.size() == 1 && args[0].kind != Value::Kind::dict)) error("dict() takes a dict or keywords");
      Dict out = args.empty() ? Dict{} : *args[0].dict;
      for (const auto& [k, v] : keywords) set_key(out, k, v);
      return Value::of_dict(std::move(out));
    }
    if (name.compare(0, 4, "str.") == 0 && f.list && !f.list->empty()) {
      const std::string& self = (*f.list)[0].s;
      const std::string m = name.substr(4);
      if (m == "split") {
        need(0, 2);
        List parts;
        if (args.empty() || args[0].kind == Value::Kind::none) {
          for (std::size_t k = 0; k < self.size();) {
            while (k < self.size() && std::isspace(static_cast<unsigned char>(self[k]))) ++k;
            std::size_t e = k;
            while (e < self.size() && !std::isspace(static_cast<unsigned char>(self[e]))) ++e;
            if (e > k) parts.push_back(Value::string(self.substr(k, e - k)));
            k = e;
          }
        } else {
          const std::string& sep = text(0);
          if (sep.empty()) error("split() with an empty separator");
          std::size_t k = 0;
          for (std::size_t at; (at = self.find(sep, k)) != std::string::npos; k = at + sep.size())
            parts.push_back(Value::string(self.substr(k, at - k)));
          parts.push_back(Value::string(self.substr(k)));
        }
        return Value::of_list(std::move(parts));
      }
      if (m == "strip" || m == "lstrip" || m == "rstrip") {
        need(0, 0);
        std::string s = self;
        if (m != "rstrip") s.erase(0, s.find_first_not_of(" \t\r\n"));
        if (m != "lstrip") s.erase(s.find_last_not_of(" \t\r\n") + 1);
        return Value::string(s);
      }
      if (m == "lower" || m == "upper") {
        need(0, 0);
        std::string s = self;
        for (char& c : s) c = static_cast<char>(m == "lower" ? std::tolower(static_cast<unsigned char>(c)) : std::toupper(static_cast<unsigned char>(c)));
        return Value::string(s);
      }
      if (m == "startswith" || m == "endswith") {
        need(1, 1);
        const std::string& p = text(0);
        const bool yes = p.size() <= self.size() &&
                         (m == "startswith" ? self.compare(0, p.size(), p) == 0 : self.compare(self.size() - p.size(), p.size(), p) == 0);
        return Value::boolean(yes);
      }
      if (m == "replace") {
        need(2, 2);
        const std::string &from = text(0), &to = text(1);
        if (from.empty()) error("replace() of an empty text");
        std::string out;
        std::size_t k = 0;
        for (std::size_t at; (at = self.find(from, k)) != std::string::npos; k = at + from.size()) {
          out += self.substr(k, at - k) + to;
          if (out.size() > max_string) error("expected a text of at most 16 MiB, found more");
        }
        return Value::string(out + self.substr(k));
      }
      if (m == "join") {
        need(1, 1);
        if (args[0].kind != Value::Kind::list) error("join() needs a list");
        std::string out;
        for (std::size_t k = 0; k < args[0].list->size(); ++k) {
          const Value& x = (*args[0].list)[k];
          if (x.kind != Value::Kind::string) error("join() of a list with a " + std::string(type_name(x)));
          out += (k ? self : "") + x.s;
          if (out.size() > max_string) error("expected a text of at most 16 MiB, found more");
        }
        return Value::string(out);
      }
      error(outside("the string method " + m + "()"));
    }
    if (name.compare(0, 5, "dict.") == 0 && f.list && !f.list->empty()) {
      const Dict& self = *(*f.list)[0].dict;
      const std::string m = name.substr(5);
      if (m == "get") {
        need(1, 2);
        if (const Value* v = dict_find(self, text(0))) return *v;
        return args.size() == 2 ? args[1] : Value{};
      }
      need(0, 0);
      List out;
      for (const auto& [k, v] : self) {
        if (m == "keys") out.push_back(Value::string(k));
        else if (m == "values") out.push_back(v);
        else out.push_back(Value::of_list({Value::string(k), v}));
      }
      return Value::of_list(std::move(out));
    }
    if (name == "xacro.load_yaml") {
      need(1, 1);
      return load_yaml(resolve_path(text(0)), where);
    }
    if (name == "xacro.warning" || name == "xacro.message" || name == "xacro.print_location" || name == "xacro.error")
      return Value::string("");  // messages for a person running xacro; the expansion is the same without them
    if (name == "xacro.fatal") {
      std::string message;
      for (const Value& x : args) message += (message.empty() ? "" : " ") + str(x);
      fail(where, "xacro.fatal", message);
    }
    if (name == "xacro.arg") {
      need(1, 1);
      const auto it = args_.find(text(0));
      if (it == args_.end()) error("the argument " + quote(text(0)) + " is not defined");
      return Value::string(it->second);
    }
    if (name == "xacro.abs_filename") {
      need(1, 1);
      return Value::string(resolve_path(text(0)));
    }
    if (name == "xacro.dotify") {
      need(1, 1);
      return args[0];
    }
    error(outside("the function " + name + "()"));
    return Value{};
  }

  // --- YAML

  /// The YAML as values; every node counts as a step (an alias is read again at each use, so a
  /// file of aliases of aliases is bounded by the steps, not by its size).
  Value from_yaml(const YAML::Node& node, int depth, const Location& where) {
    if (depth > max_xml_depth) fail(where, "xacro.load_yaml", "expected YAML nested at most 64 deep");
    step(where);
    switch (node.Type()) {
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined: return Value{};
      case YAML::NodeType::Sequence: {
        List items;
        for (const YAML::Node& item : node) items.push_back(from_yaml(item, depth + 1, where));
        return Value::of_list(std::move(items));
      }
      case YAML::NodeType::Map: {
        Dict items;
        for (const auto& item : node) set_key(items, item.first.as<std::string>(), from_yaml(item.second, depth + 1, where));
        return Value::of_dict(std::move(items));
      }
      case YAML::NodeType::Scalar: break;
    }
    const std::string& s = node.Scalar();
    const std::string& tag = node.Tag();
    static const std::pair<const char*, double> units[] = {{"!radians", 1.0}, {"!degrees", M_PI / 180.0}, {"!meters", 1.0},
                                                           {"!millimeters", 0.001}, {"!foot", 0.3048}, {"!inches", 0.0254}};
    for (const auto& [unit, factor] : units)
      if (tag == unit) {
        const auto x = parse_float(s);
        if (!x) fail(where, "xacro.load_yaml", outside("a " + std::string(unit) + " value that is an expression (" + quote(s) + ")"));
        return Value::real(*x * factor);
      }
    if (tag == "!") return Value::string(s);  // quoted
    if (s == "true" || s == "True" || s == "TRUE") return Value::boolean(true);
    if (s == "false" || s == "False" || s == "FALSE") return Value::boolean(false);
    if (s == "~" || s == "null" || s == "Null" || s == "NULL") return Value{};
    if (const auto x = parse_int(s); x && s.find_first_of(" \t") == std::string::npos) return Value::integer(*x);
    if (const auto x = parse_float(s); x && s.find_first_of(" \t") == std::string::npos) return Value::real(*x);
    if (s == ".inf" || s == "+.inf") return Value::real(HUGE_VAL);
    if (s == "-.inf") return Value::real(-HUGE_VAL);
    if (s == ".nan") return Value::real(std::nan(""));
    return Value::string(s);
  }

  /// A YAML file as values, read once however often it is loaded.
  Value load_yaml(const std::string& path, const Location& where) {
    const std::string key = canonical(path);
    if (const auto it = yaml_.find(key); it != yaml_.end()) return it->second;
    return yaml_[key] = read_yaml(path, where);
  }

  Value read_yaml(const std::string& path, const Location& where) {
    std::string text;
    if (const auto problem = read_input_file(path, false, text)) fail(where, "xacro.load_yaml", path + ": " + problem->why);
    try {
      return from_yaml(YAML::Load(text), 0, {path});
    } catch (const YAML::Exception& e) {
      fail({path, e.mark.line + 1, e.mark.column + 1}, "", "malformed YAML: " + e.msg);
    }
  }

  // --- Elements

  static bool is_xacro(const Node& node) { return node.name.compare(0, 6, "xacro:") == 0; }

  void check_attributes(const Node& node, std::initializer_list<const char*> required,
                        std::initializer_list<const char*> optional) {
    for (const char* r : required)
      if (node.attribute(r) == nullptr) fail(node.where, "<" + node.name + ">", "expected the attribute " + std::string(r) + ", found none");
    for (const auto& attribute : node.attributes) {
      const auto is = [&](const char* x) { return attribute.first == x; };
      if (std::none_of(required.begin(), required.end(), is) && std::none_of(optional.begin(), optional.end(), is))
        fail(node.where, "<" + node.name + ">", "unknown attribute " + quote(attribute.first));
    }
  }

  bool boolean(const Value& v, const std::string& written, const Location& where, const std::string& field) {
    if (v.kind == Value::Kind::string) {
      if (v.s == "true" || v.s == "True") return true;
      if (v.s == "false" || v.s == "False") return false;
      if (const auto x = parse_int(v.s)) return *x != 0;
      fail(where, field, "expected a boolean (true, false, 1, 0), found " + quote(v.s) + " (from " + quote(written) + ")");
    }
    return truth(v);
  }

  void eval_attributes(const Node& node, Scope& symbols, Node& out) {
    for (const auto& [k, v] : node.attributes) {
      if (k.compare(0, 6, "xacro:") == 0 || k == "xmlns:xacro") continue;
      out.attributes.emplace_back(k, eval_string(v, symbols, node.where));
    }
  }

  void emitted(const Node& node) {
    output_ += node.name.size() + 16;
    for (const auto& [k, v] : node.attributes) output_ += k.size() + v.size() + 4;
    if (output_ > max_xacro_output)
      fail(node.where, "", "expected an expansion of at most " + std::to_string(max_xacro_output >> 20) + " MiB, found more");
  }

  /// xacro drops the comments right before a xacro element (its documentation); a blank line
  /// ends them. The position `end` in `out` is where the element's expansion goes.
  static void drop_comments_before(std::vector<Node>& out, std::size_t end) {
    std::ptrdiff_t p = static_cast<std::ptrdiff_t>(end) - 1;
    while (p >= 0) {
      const Node& n = out[static_cast<std::size_t>(p)];
      if (n.kind == Node::Kind::text && blank(n.name) && newlines(n.name) <= 1) --p;
      if (p >= 0 && out[static_cast<std::size_t>(p)].kind == Node::Kind::comment) {
        out.erase(out.begin() + p);
        --p;
      } else {
        return;
      }
    }
  }

  static Node stop_mark() {
    Node n;
    n.kind = Node::Kind::text;
    n.name = "\n\n";
    return n;
  }

  void eval_children(const std::vector<Node>& in, Scope& symbols, Macros& macros, std::vector<Node>& out, Node* parent) {
    for (const Node& child : in) {
      step(child.where);
      switch (child.kind) {
        case Node::Kind::element: eval_element(child, symbols, macros, out, parent); break;
        case Node::Kind::text: {
          Node text = child;
          text.name = eval_string(child.name, symbols, child.where);
          output_ += text.name.size();
          emitted(text);
          out.push_back(std::move(text));
          break;
        }
        case Node::Kind::comment:
          if (child.name.find("xacro:eval-comments") != std::string::npos)
            fail(child.where, "<!-- xacro:eval-comments -->", outside("evaluating comments"));
          out.push_back(child);
          break;
      }
    }
  }

  /// The element with its attributes and children evaluated (a plain element, or an inserted block).
  void eval_plain(const Node& node, Scope& symbols, Macros& macros, std::vector<Node>& out) {
    Node copy;
    copy.name = node.name;
    copy.where = node.where;
    eval_attributes(node, symbols, copy);
    eval_children(node.children, symbols, macros, copy.children, &copy);
    emitted(copy);
    out.push_back(std::move(copy));
  }

  void eval_element(const Node& node, Scope& symbols, Macros& macros, std::vector<Node>& out, Node* parent) {
    if (++nesting_ > 2 * max_xml_depth + 2 * max_xacro_macro_depth)
      fail(node.where, "", "expected elements and macro calls nested at most " +
                               std::to_string(2 * max_xml_depth + 2 * max_xacro_macro_depth) + " deep");
    struct Unnest {
      int& n;
      ~Unnest() { --n; }
    } unnest{nesting_};
    if (!is_xacro(node)) return eval_plain(node, symbols, macros, out);
    const std::string tag = node.name.substr(6);
    const std::string field = "<" + node.name + ">";
    if (tag == "property") return grab_property(node, symbols, out);
    if (tag == "macro") return grab_macro(node, macros, out);
    if (tag == "arg") {
      check_attributes(node, {"name", "default"}, {});
      const std::string name = *node.attribute("name");
      if (!args_.count(name)) args_[name] = eval_string(*node.attribute("default"), symbols, node.where);
      drop_comments_before(out, out.size());
      return;
    }
    if (tag == "if" || tag == "unless") {
      check_attributes(node, {"value"}, {});
      const std::string& written = *node.attribute("value");
      bool keep = boolean(eval_text(written, symbols, node.where), written, node.where, field + ".value");
      if (tag == "unless") keep = !keep;
      drop_comments_before(out, out.size());
      std::vector<Node> content;
      if (keep) eval_children(node.children, symbols, macros, content, parent);
      for (Node& n : content) out.push_back(std::move(n));
      out.push_back(stop_mark());
      return;
    }
    if (tag == "include") return include(node, symbols, macros, out, parent);
    if (tag == "insert_block") {
      check_attributes(node, {"name"}, {});
      const std::string name = eval_string(*node.attribute("name"), symbols, node.where);
      Value block;
      if (Scope* s = symbols.holder("**" + name)) block = s->table["**" + name].value;
      else if (Scope* t = symbols.holder("*" + name)) block = t->table["*" + name].value;
      else fail(node.where, field, "no block named " + quote(name) + " (a *" + name + " parameter or a block property)");
      if (block.kind != Value::Kind::block || !block.node) fail(node.where, field, quote(name) + " is not a block");
      const std::shared_ptr<const Node> keep = block.node;
      if (block.content_only) eval_children(keep->children, symbols, macros, out, parent);
      else eval_plain(*keep, symbols, macros, out);
      return;
    }
    if (tag == "element") {
      const std::string* name = node.attribute("xacro:name");
      if (name == nullptr) fail(node.where, field, "expected the attribute xacro:name, found none");
      Node renamed = node;
      renamed.name = eval_string(*name, symbols, node.where);
      if (renamed.name.empty()) fail(node.where, field + ".xacro:name", "expected a name, found an empty one");
      renamed.attributes.erase(std::remove_if(renamed.attributes.begin(), renamed.attributes.end(),
                                              [](const auto& a) { return a.first == "xacro:name"; }),
                               renamed.attributes.end());
      return eval_element(renamed, symbols, macros, out, parent);
    }
    if (tag == "attribute") {
      check_attributes(node, {"name", "value"}, {});
      const std::string name = eval_string(*node.attribute("name"), symbols, node.where);
      if (name.empty()) fail(node.where, field + ".name", "expected a name, found an empty one");
      if (parent == nullptr) fail(node.where, field, "expected it inside an element, found it at the top");
      parent->set_attribute(name, eval_string(*node.attribute("value"), symbols, node.where));
      return;
    }
    if (tag == "call") {
      const std::string* name = node.attribute("macro");
      if (name == nullptr) fail(node.where, field, "expected the attribute macro, found none");
      Node renamed = node;
      renamed.name = "xacro:" + eval_string(*name, symbols, node.where);
      renamed.attributes.erase(std::remove_if(renamed.attributes.begin(), renamed.attributes.end(),
                                              [](const auto& a) { return a.first == "macro"; }),
                               renamed.attributes.end());
      const std::string called = renamed.name.substr(6);
      if (macros.find(called) == nullptr) fail(node.where, field + ".macro", "no macro named " + quote(called));
      return call_macro(renamed, *macros.find(called), symbols, macros, out, parent);
    }
    if (const Macro* macro = macros.find(tag)) return call_macro(node, *macro, symbols, macros, out, parent);
    static const char* const refused[] = {"eval-comments"};
    for (const char* r : refused)
      if (tag == r) fail(node.where, field, outside(field));
    if (tag.find('.') != std::string::npos)
      fail(node.where, field, outside("a macro in a namespace (" + field + ", from an include with ns=)"));
    fail(node.where, field, "no macro named " + quote(tag) + " (defined before this point, in this scope)");
  }

  void grab_property(const Node& node, Scope& symbols, std::vector<Node>& out) {
    check_attributes(node, {"name"}, {"value", "default", "remove", "scope", "lazy_eval"});
    const std::string field = "<xacro:property>";
    const std::string name = eval_string(*node.attribute("name"), symbols, node.where);
    if (!valid_name(name)) fail(node.where, field + ".name", "expected a Python identifier, found " + quote(name));
    if (name.compare(0, 2, "__") == 0) fail(node.where, field + ".name", "expected a name that does not start with '__', found " + quote(name));
    const std::string* value = node.attribute("value");
    const std::string* fallback = node.attribute("default");
    const std::string* remove_text = node.attribute("remove");
    const bool remove = remove_text && boolean(eval_text(*remove_text, symbols, node.where), *remove_text, node.where, field + ".remove");
    if ((value != nullptr) + (fallback != nullptr) + remove > 1)
      fail(node.where, field, "the attributes value, default and remove exclude each other (property " + quote(name) + ")");
    drop_comments_before(out, out.size());
    if (remove) {
      for (Scope* s = &symbols; s != nullptr; s = s->parent) s->table.erase(name);
      return;
    }
    std::optional<std::string> text;
    if (value) text = *value;
    if (fallback) {
      if (symbols.holder(name)) return;
      text = *fallback;
    }
    const std::string* lazy_text = node.attribute("lazy_eval");
    bool lazy = !lazy_text || boolean(eval_text(*lazy_text, symbols, node.where), *lazy_text, node.where, field + ".lazy_eval");
    const std::string* scope = node.attribute("scope");
    Scope* target = &symbols;
    if (scope && *scope == "global") target = symbols.top(), lazy = false;
    else if (scope && *scope == "parent") {
      if (symbols.parent == nullptr) return;  // xacro: no parent scope at the top (a warning)
      target = symbols.parent, lazy = false;
    } else if (scope) {
      fail(node.where, field + ".scope", "expected parent or global, found " + quote(*scope));
    }
    Scope::Entry entry;
    if (!text) {  // a block property: its content, inserted by insert_block
      entry.value.kind = Value::Kind::block;
      step(node.where, size(node));
      entry.value.node = std::make_shared<const Node>(node);
      entry.value.content_only = true;
      target->table["**" + name] = entry;
      return;
    }
    Value v = lazy ? Value::string(*text) : eval_text(*text, symbols, node.where);
    v = literal(v);
    entry.unevaluated = lazy && v.kind == Value::Kind::string;
    entry.value = v;
    target->table[name] = entry;
  }

  void grab_macro(const Node& node, Macros& macros, std::vector<Node>& out) {
    check_attributes(node, {"name"}, {"params"});
    const std::string field = "<xacro:macro>";
    std::string name = *node.attribute("name");
    if (name.compare(0, 6, "xacro:") == 0) name = name.substr(6);
    if (name == "call") fail(node.where, field + ".name", "'call' is not a macro name (it is <xacro:call>)");
    if (name.find('.') != std::string::npos) fail(node.where, field + ".name", "expected a name without '.', found " + quote(name));
    if (name.empty()) fail(node.where, field + ".name", "expected a name, found an empty one");
    auto macro = std::make_shared<Macro>();
    step(node.where, size(node));
    macro->body = std::make_shared<const Node>(node);
    std::string params = node.attribute("params") ? *node.attribute("params") : "";
    while (params.find_first_not_of(" \t\r\n") != std::string::npos) {
      const Param p = parse_param(params);
      if (p.name.empty()) fail(node.where, field + ".params", "expected a parameter name, found " + quote(params));
      if (p.name[0] == '*' && p.has_default) fail(node.where, field + ".params", "a block parameter (" + p.name + ") takes no default");
      macro->params.push_back(p.name);
      if (p.has_default && (p.forward || p.value)) macro->defaults[p.name] = {p.forward, p.value};
      else if (p.has_default) macro->defaults[p.name] = {false, std::string()};
      params = p.rest;
    }
    macros.table[name] = std::move(macro);
    drop_comments_before(out, out.size());
  }

  void call_macro(const Node& node, const Macro& macro, Scope& symbols, Macros& macros, std::vector<Node>& out, Node* parent) {
    const std::string field = "<" + node.name + ">";
    if (macro_depth_ >= max_xacro_macro_depth)
      fail(node.where, field, "expected macro calls nested at most " + std::to_string(max_xacro_macro_depth) +
                                  " deep, found more (a macro that calls itself without end?)");
    Scope scoped;
    scoped.parent = &symbols;
    Macros scoped_macros;
    scoped_macros.parent = &macros;
    std::vector<std::string> params = macro.params;
    for (const auto& [k, v] : node.attributes) {
      const auto it = std::find(params.begin(), params.end(), k);
      if (it == params.end()) {
        std::string known;
        for (const std::string& p : macro.params) known += (known.empty() ? "" : ", ") + p;
        fail(node.where, field + "." + k, "the macro has no parameter " + quote(k) + " (its parameters: " + known + ")");
      }
      params.erase(it);
      scoped.table[k] = {literal(eval_text(v, symbols, node.where)), false};
    }
    std::vector<Node> content;
    Node holder;
    holder.name = node.name;
    eval_children(node.children, symbols, macros, content, &holder);
    auto block = std::find_if(content.begin(), content.end(), [](const Node& n) { return n.kind == Node::Kind::element; });
    for (auto p = params.begin(); p != params.end();) {
      if ((*p)[0] != '*') {
        ++p;
        continue;
      }
      if (block == content.end()) fail(node.where, field, "expected a block for the parameter " + *p + ", found none");
      Value v;
      v.kind = Value::Kind::block;
      v.node = std::make_shared<const Node>(*block);
      v.content_only = p->compare(0, 2, "**") == 0;
      scoped.table[*p] = {v, false};
      p = params.erase(p);
      block = std::find_if(block + 1, content.end(), [](const Node& n) { return n.kind == Node::Kind::element; });
    }
    if (block != content.end()) fail(block->where, field, "a block <" + block->name + "> that no *parameter takes");
    for (auto p = params.begin(); p != params.end();) {
      const auto d = macro.defaults.find(*p);
      if (d == macro.defaults.end()) {
        ++p;
        continue;
      }
      const auto& [forward, fallback] = d->second;
      Value v;
      if (forward && symbols.holder(*p)) v = lookup(*p, symbols, node.where);
      else if (forward && !fallback) fail(node.where, field + "." + *p, "no property " + quote(*p) + " to forward (^) from the caller");
      else v = eval_text(fallback.value_or(""), symbols, macro.body->where);
      scoped.table[*p] = {literal(v), false};
      p = params.erase(p);
    }
    if (!params.empty()) {
      std::string missing;
      for (const std::string& p : params) missing += (missing.empty() ? "" : ", ") + p;
      fail(node.where, field, "expected a value for the parameters " + missing + " (no default), found none");
    }
    ++macro_depth_;
    std::vector<Node> expansion;  // apart: its comments are the body's, never the caller's to drop
    eval_children(macro.body->children, scoped, scoped_macros, expansion, parent);
    --macro_depth_;
    drop_comments_before(out, out.size());
    for (Node& n : expansion) out.push_back(std::move(n));
    out.push_back(stop_mark());
  }

  void include(const Node& node, Scope& symbols, Macros& macros, std::vector<Node>& out, Node* parent) {
    check_attributes(node, {"filename"}, {"ns", "optional"});
    const std::string field = "<xacro:include>";
    if (node.attribute("ns")) fail(node.where, field + ".ns", outside("an include into a namespace (ns=)"));
    const std::string name = eval_string(*node.attribute("filename"), symbols, node.where);
    if (name.find_first_of("*?[") != std::string::npos) fail(node.where, field + ".filename", outside("an include of a glob pattern (" + quote(name) + ")"));
    const std::string* optional_text = node.attribute("optional");
    const bool optional = optional_text && boolean(Value::string(*optional_text), *optional_text, node.where, field + ".optional");
    if (include_depth_ >= max_xacro_include_depth)
      fail(node.where, field, "expected includes nested at most " + std::to_string(max_xacro_include_depth) +
                                  " deep, found more (a file that includes itself?)");
    const std::string path = resolve_path(name);
    std::string text;
    if (!trees_.count(canonical(path)))
      if (const auto problem = read_input_file(path, false, text)) {
        if (optional && !problem->not_a_file) return;
        fail(node.where, field + ".filename", path + ": " + problem->why);
      }
    const Node& root = parse(path, text);
    files_.push_back(path);
    ++include_depth_;
    std::vector<Node> expansion;
    eval_children(root.children, symbols, macros, expansion, parent);
    --include_depth_;
    files_.pop_back();
    if (parent != nullptr)
      for (const auto& [k, v] : root.attributes)
        if (k.compare(0, 6, "xmlns:") == 0 && k != "xmlns:xacro" && parent->attribute(k) == nullptr) parent->set_attribute(k, v);
    drop_comments_before(out, out.size());
    for (Node& n : expansion) out.push_back(std::move(n));
    out.push_back(stop_mark());
  }

  std::map<std::string, std::string> args_;
  std::vector<std::pair<std::string, std::string>> packages_;
  std::map<std::string, std::unique_ptr<const Node>> trees_;  // every file read, by canonical path
  std::map<std::string, Value> yaml_;                          // every YAML file loaded
  std::vector<std::string> files_;            // the file being read, and those that include it
  Scope globals_;
  Macros macros_;
  long steps_ = 0;
  std::size_t output_ = 0, computed_ = 0;
  int macro_depth_ = 0, include_depth_ = 0, resolve_depth_ = 0, nesting_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Writing the expansion: one element per line, each line's source noted

/// Writes the expansion, one element per line, noting each line's source (lines counted as the
/// text grows, never by reading it again).
class Writer {
 public:
  explicit Writer(XacroExpansion& expansion) : x_(expansion) {}

  void write(const Node& node, int depth) {
    switch (node.kind) {
      case Node::Kind::text: return escaped(node.name, false);
      case Node::Kind::comment: {
        std::string text = node.name;
        for (std::size_t at; (at = text.find("--")) != std::string::npos;) text.replace(at, 2, "- -");
        return put("<!--" + text + "-->");
      }
      case Node::Kind::element: break;
    }
    if (!x_.text.empty() && x_.text.back() != '\n') put("\n");
    if (x_.line_source.size() <= line_) x_.line_source.resize(line_ + 1);
    x_.line_source[line_] = node.where;
    put(std::string(static_cast<std::size_t>(depth) * 2, ' ') + "<" + node.name);
    for (const auto& [k, v] : node.attributes) {
      put(" " + k + "=\"");
      escaped(v, true);
      put("\"");
    }
    const bool empty = std::all_of(node.children.begin(), node.children.end(),
                                   [](const Node& c) { return c.kind == Node::Kind::text && blank(c.name); });
    if (empty) return put("/>");
    put(">");
    bool elements = false;
    for (const Node& child : node.children) {
      if (child.kind == Node::Kind::text && blank(child.name)) continue;  // the layout is this writer's
      elements = elements || child.kind == Node::Kind::element;
      write(child, depth + 1);
    }
    if (elements) put("\n" + std::string(static_cast<std::size_t>(depth) * 2, ' '));
    put("</" + node.name + ">");
  }

 private:
  void put(const std::string& text) {
    line_ += static_cast<std::size_t>(newlines(text));
    x_.text += text;
  }
  void escaped(const std::string& text, bool attribute) {
    std::string out;
    for (char c : text) {
      switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += attribute ? "&quot;" : "\""; break;
        default: out += c;
      }
    }
    put(out);
  }

  XacroExpansion& x_;
  std::size_t line_ = 0;  // of the end of the text, from 0
};

std::string shell_free_message(const std::string& text) {
  std::string out = text;
  while (!out.empty() && std::isspace(static_cast<unsigned char>(out.back()))) out.pop_back();
  if (out.size() > 2000) out = out.substr(0, 2000) + " ...";
  return out;
}

}  // namespace

XacroExpansion expand_xacro_builtin(const std::string& path, const std::string& text, const LoadOptions& options) {
  Expander expander(path, options);
  const Node root = expander.expand(text);
  XacroExpansion expansion;
  expansion.expander = "eomgen's built-in expander";
  Writer(expansion).write(root, 0);
  expansion.text += '\n';
  return expansion;
}

std::string find_xacro_program() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs = path;
  for (std::size_t a = 0; a <= dirs.size();) {
    std::size_t b = dirs.find(':', a);
    if (b == std::string::npos) b = dirs.size();
    const std::string dir = b > a ? dirs.substr(a, b - a) : ".";
    const std::string candidate = dir + "/xacro";
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    a = b + 1;
  }
  return "";
}

XacroExpansion run_xacro_program(const std::string& program, const std::string& path, const LoadOptions& options,
                                 double timeout_seconds) {
  const std::string who = "ROS's xacro (" + program + ")";
  std::vector<std::string> argv_text{program, path};
  for (const std::string& a : options.xacro_args) argv_text.push_back(a);
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  // The environment, with the --package-path folders' parents first on ROS_PACKAGE_PATH.
  std::vector<std::string> env_text;
  std::string ros_package_path;
  for (const std::string& p : options.package_paths) {
    const std::size_t sep = p.find('=');
    std::string dir = sep == std::string::npos ? p : p.substr(sep + 1);
    const std::size_t slash = dir.rfind('/');
    dir = slash == std::string::npos ? "." : dir.substr(0, slash);
    ros_package_path += (ros_package_path.empty() ? "" : ":") + dir;
  }
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    std::string entry = *e;
    if (!ros_package_path.empty() && entry.compare(0, 17, "ROS_PACKAGE_PATH=") == 0) {
      ros_package_path += ":" + entry.substr(17);
      continue;
    }
    env_text.push_back(entry);
  }
  if (!ros_package_path.empty()) env_text.push_back("ROS_PACKAGE_PATH=" + ros_package_path);
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0) throw DescriptionError({path}, "", who + " cannot be run: " + std::strerror(errno));
  if (::pipe(err_pipe) != 0) {
    ::close(out_pipe[0]), ::close(out_pipe[1]);
    throw DescriptionError({path}, "", who + " cannot be run: " + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) posix_spawn_file_actions_addclose(&actions, fd);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (spawned != 0) {
    ::close(out_pipe[0]), ::close(err_pipe[0]);
    throw DescriptionError({path}, "", who + " cannot be run: " + std::strerror(spawned));
  }

  std::string out, err;
  bool timed_out = false, too_long = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  int open_fds = 2;
  while (open_fds > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    const int ready = ::poll(fds, 2, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno != EINTR) break;
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      char buf[65536];
      const ssize_t n = ::read(fds[k].fd, buf, sizeof buf);
      if (n <= 0) {
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
        continue;
      }
      std::string& into = k == 0 ? out : err;
      if (into.size() < max_xacro_output) into.append(buf, static_cast<std::size_t>(n));
      else too_long = true;
    }
    if (too_long) break;
  }
  for (const pollfd& f : fds)
    if (f.fd >= 0) ::close(f.fd);
  if (timed_out || too_long) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    throw DescriptionError({path}, "", who + " did not finish within " + model::shortest_decimal(timeout_seconds) + " s");
  if (too_long)
    throw DescriptionError({path}, "", who + " wrote more than " + std::to_string(max_xacro_output >> 20) + " MiB");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    throw DescriptionError({path}, "", who + " failed (" + how + "): " + shell_free_message(err));
  }
  XacroExpansion expansion;
  expansion.text = std::move(out);
  expansion.expander = who;
  return expansion;
}

XacroExpansion expand_xacro(const std::string& path, const std::string& text, const LoadOptions& options) {
  if (options.xacro && *options.xacro == "builtin") return expand_xacro_builtin(path, text, options);
  if (options.xacro) return run_xacro_program(*options.xacro, path, options);
  const std::string program = find_xacro_program();
  if (!program.empty()) return run_xacro_program(program, path, options);
  return expand_xacro_builtin(path, text, options);
}

model::Model load_xacro(const std::string& path, const std::string& text, const LoadOptions& options) {
  const XacroExpansion expansion = expand_xacro(path, text, options);
  model::Model m = load_urdf_text(expansion.text, "the expansion of " + path, options,
                                  [&](const model::Location& at) { return xacro_source(expansion, path, at); });
  m.source = path;
  m.format = "xacro, expanded by " + expansion.expander + "; URDF read by urdfdom";
  return m;
}

model::Location xacro_source(const XacroExpansion& expansion, const std::string& path, const model::Location& at) {
  const std::size_t line = at.line > 0 ? static_cast<std::size_t>(at.line - 1) : expansion.line_source.size();
  if (line < expansion.line_source.size() && !expansion.line_source[line].file.empty()) return expansion.line_source[line];
  return {"the expansion of " + path, at.line, at.column};
}

}  // namespace eomgen::description
