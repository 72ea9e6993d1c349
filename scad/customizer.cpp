#include "scad/customizer.hpp"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cstdlib>
#include <cstring>

#include "scad/interpreter.hpp"
#include "scad/number_format.hpp"

namespace csgeval::scad {

namespace pt = boost::property_tree;

namespace {

// comment_lexer.l's tokens: numbers, words (runs without "([ ],\":)" and quoted strings), and
// the punctuation [ ] , :.
struct ParameterToken {
  enum Kind { kNumber, kWord, kPunct, kEnd } kind;
  double number = 0;
  std::string text;
  char punct = 0;
};

std::size_t number_length(const std::string& s, std::size_t i) {
  std::size_t j = i;
  if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
  const std::size_t start = j;
  while (j < s.size() && std::isdigit((unsigned char)s[j])) ++j;
  std::size_t whole = j - start, fraction = 0;
  if (j < s.size() && s[j] == '.') {
    std::size_t k = j + 1;
    while (k < s.size() && std::isdigit((unsigned char)s[k])) ++k;
    fraction = k - j - 1;
    if (whole || fraction) j = k;
  }
  if (!whole && !fraction) return 0;
  if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
    std::size_t k = j + 1;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    std::size_t d = k;
    while (d < s.size() && std::isdigit((unsigned char)s[d])) ++d;
    if (d > k) j = d;
  }
  return j - i;
}

std::vector<ParameterToken> tokenize(const std::string& s) {
  std::vector<ParameterToken> out;
  std::size_t i = 0;
  auto word_char = [](char c) { return !std::strchr("([ ],\":)", c); };
  while (i < s.size()) {
    const char c = s[i];
    if (c == '[' || c == ']' || c == ',' || c == ':') {
      out.push_back({ParameterToken::kPunct, 0, "", c});
      ++i;
    } else if (c == ' ' || c == '\t') {
      ++i;
    } else if (c == '"') {
      std::string text;
      ++i;
      while (i < s.size() && s[i] != '"') {
        if (s[i] == '\\' && i + 1 < s.size()) {
          const char e = s[i + 1];
          const char r = e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e == '\\' ? '\\' : e == '"' ? '"' : 0;
          if (r) {
            text += r;
            i += 2;
            continue;
          }
        }
        if (s[i] != '\n') text += s[i];
        ++i;
      }
      ++i;
      out.push_back({ParameterToken::kWord, 0, text, 0});
    } else {
      std::size_t word = 0;
      while (i + word < s.size() && word_char(s[i + word])) ++word;
      const std::size_t number = number_length(s, i);
      if (number > 0 && number >= word) {
        out.push_back({ParameterToken::kNumber, std::strtod(s.substr(i, number).c_str(), nullptr), "", 0});
        i += number;
      } else if (word > 0) {
        out.push_back({ParameterToken::kWord, 0, s.substr(i, word), 0});
        i += word;
      } else {
        ++i;  // '(' and ')' are dropped
      }
    }
  }
  out.push_back({ParameterToken::kEnd, 0, "", 0});
  return out;
}

class ValueParser {
 public:
  explicit ValueParser(std::vector<ParameterToken> t) : t_(std::move(t)) {}

  ExpressionPtr parse() {
    ExpressionPtr e = expr();
    if (!e || t_[i_].kind != ParameterToken::kEnd) return nullptr;
    return e;
  }

 private:
  bool punct(char c) const { return t_[i_].kind == ParameterToken::kPunct && t_[i_].punct == c; }
  static ExpressionPtr literal(Value v) { return std::make_unique<LiteralExpr>(std::move(v), Location{}); }

  // word: WORD | word NUM | NUM word | word WORD, joined with spaces.
  bool word(std::string& out) {
    const std::size_t start = i_;
    std::string text;
    bool words = false;
    while (t_[i_].kind == ParameterToken::kWord || t_[i_].kind == ParameterToken::kNumber) {
      if (t_[i_].kind == ParameterToken::kWord) words = true;
      if (!text.empty()) text += ' ';
      text += t_[i_].kind == ParameterToken::kWord ? t_[i_].text : format_stream_number(t_[i_].number);
      ++i_;
    }
    if (!words) {
      i_ = start;
      return false;
    }
    out = text;
    return true;
  }

  // value: num | wordexpr | labeled pair.
  ExpressionPtr value() {
    ExpressionPtr first = atom();
    if (!first || !punct(':')) return first;
    ++i_;
    ExpressionPtr second = atom();
    if (!second) return nullptr;
    auto v = std::make_unique<VectorExpr>(Location{});
    v->elements.push_back(std::move(first));
    v->elements.push_back(std::move(second));
    return v;
  }

  ExpressionPtr atom() {
    std::string text;
    if (word(text)) return literal(Value(text));
    if (t_[i_].kind == ParameterToken::kNumber) return literal(Value(t_[i_++].number));
    return nullptr;
  }

  ExpressionPtr expr() {
    if (!punct('[')) return atom();
    ++i_;
    const std::size_t start = i_;
    if (t_[i_].kind == ParameterToken::kNumber && t_[i_ + 1].kind == ParameterToken::kPunct && t_[i_ + 1].punct == ':' &&
        t_[i_ + 2].kind == ParameterToken::kNumber) {
      // [num : num] or [num : num : num]
      ExpressionPtr a = literal(Value(t_[i_].number)), b = literal(Value(t_[i_ + 2].number));
      i_ += 3;
      if (punct(']')) {
        ++i_;
        return std::make_unique<RangeExpr>(std::move(a), nullptr, std::move(b), Location{});
      }
      if (punct(':') && t_[i_ + 1].kind == ParameterToken::kNumber && t_[i_ + 2].kind == ParameterToken::kPunct &&
          t_[i_ + 2].punct == ']') {
        ExpressionPtr c = literal(Value(t_[i_ + 1].number));
        i_ += 3;
        return std::make_unique<RangeExpr>(std::move(a), std::move(b), std::move(c), Location{});
      }
      i_ = start;
    }
    auto v = std::make_unique<VectorExpr>(Location{});
    while (true) {
      ExpressionPtr e = value();
      if (!e) return nullptr;
      v->elements.push_back(std::move(e));
      if (punct(']')) {
        ++i_;
        return v;
      }
      if (!punct(',')) return nullptr;
      ++i_;
    }
  }

  std::vector<ParameterToken> t_;
  std::size_t i_ = 0;
};

// ptree's get_value<bool>: "0"/"1", else "true"/"false"; anything else throws.
bool parse_bool(const std::string& s) {
  if (s == "1" || s == "true") return true;
  if (s == "0" || s == "false") return false;
  throw pt::ptree_bad_data("conversion of data to type \"b\" failed", s);
}

}  // namespace

ExpressionPtr parse_parameter_value(const std::string& text) { return ValueParser(tokenize(text)).parse(); }

void apply_parameter_set(Session& session, FileModule& main, const std::string& file, const std::string& set_name) {
  pt::ptree root;
  try {
    pt::read_json(file, root);
  } catch (const pt::json_parser_error& e) {
    session.messages.log(MessageGroup::kError, Location{}, "",
                         "Cannot open Parameter Set '" + file + "': " + e.what());
    return;
  }
  if (root.empty()) return;
  auto sets = root.get_child_optional("parameterSets");
  if (!sets) return;
  const pt::ptree* set = &*sets;
  if (auto it = sets->find(set_name); it != sets->not_found()) set = &it->second;
  // Defaults are evaluated in a bare context, without builtins (as OpenSCAD does).
  Interpreter in(session);
  static const std::string kNoFolder;
  Interpreter::Scoped bare(in, ContextKind::kPlain, nullptr);
  bare->document_folder = &kNoFolder;
  try {
    for (Assignment& a : main.scope.assignments) {
      for (const auto& [key, child] : *set) {
        if (key != session.symbols.name(a.name)) continue;
        const Value fallback = in.evaluate(*a.expr, bare.get());
        const std::string data = child.data();
        if (fallback.is_string()) {
          a.expr = std::make_unique<LiteralExpr>(Value(data), a.location);
        } else if (fallback.is_bool()) {
          a.expr = std::make_unique<LiteralExpr>(Value(parse_bool(data)), a.location);
        } else if (ExpressionPtr e = parse_parameter_value(data)) {
          if (in.evaluate(*e, bare.get()).type() == fallback.type()) a.expr = std::move(e);
        }
      }
    }
  } catch (const std::exception& e) {
    session.messages.log(MessageGroup::kError, Location{}, "", std::string("Cannot apply Parameter Set '") + e.what() + "'");
  } catch (const EvaluationError&) {
  } catch (const TooManyValues&) {
  }
}

}  // namespace csgeval::scad
