// The X3 grammar of a call and its argument values. The only translation unit that includes
// Spirit: its templates are expensive to compile.
//
// Lexical pieces (blanks, numbers, strings, identifiers) are small hand-written X3 primitives, so
// that numbers are read exactly (std::from_chars, not X3's approximate double_) and text is
// scanned without per-character semantic actions. Semantic actions build the Ast into ParseState.
#include "parser/grammar.hpp"

#include <boost/spirit/home/x3.hpp>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>

#include "parser/blanks.hpp"
#include "parser/identifier.hpp"
#include "parser/number_literal.hpp"
#include "parser/parse.hpp"
#include "parser/string_literal.hpp"
#include "parser/syntax_error.hpp"

namespace csgeval::parser {
namespace {

namespace x3 = boost::spirit::x3;

struct state_tag;

template <class Context>
ParseState& state_of(const Context& ctx) {
  return x3::get<state_tag>(ctx);
}

// ---- Primitives -------------------------------------------------------------------------------

// The skipper.
struct blanks_parser : x3::parser<blanks_parser> {
  using attribute_type = x3::unused_type;

  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, It const& last, Context const&, RContext&, Attribute&) const {
    // X3 asks before every token, and mostly there is nothing to skip: answer that inline.
    if (first == last || !(is_blank(*first) || *first == '/')) return false;
    const char* p = first;
    skip_blanks_or_throw(p, last);
    bool moved = p != first;
    first = p;
    return moved;
  }
};

// Matches nothing; its attribute is the position of the next token.
struct here_parser : x3::parser<here_parser> {
  using attribute_type = const char*;

  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, It const& last, Context const& ctx, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, ctx);
    attr = first;
    return true;
  }
};

// '['; its attribute is its position.
struct open_bracket_parser : x3::parser<open_bracket_parser> {
  using attribute_type = const char*;

  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, It const& last, Context const& ctx, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, ctx);
    if (first == last || *first != '[') return false;
    attr = first++;
    return true;
  }
};

// An identifier, as a view into the text.
struct identifier_parser : x3::parser<identifier_parser> {
  using attribute_type = std::string_view;
  NameUse use;

  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, It const& last, Context const& ctx, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, ctx);
    std::size_t n = identifier_length(std::string_view(first, last - first), use);
    if (n == 0) return false;
    attr = std::string_view(first, n);
    first += n;
    return true;
  }
};

// `word` at `p`, not followed by an identifier character.
bool match_keyword(const char*& p, const char* end, std::string_view word) {
  if (p == end || *p != word[0]) return false;  // the usual answer, without a memcmp call
  if (std::size_t(end - p) < word.size() || std::string_view(p, word.size()) != word) return false;
  const char* after = p + word.size();
  if (after != end && is_identifier_char(*after)) return false;
  p = after;
  return true;
}

struct keyword_parser : x3::parser<keyword_parser> {
  using attribute_type = x3::unused_type;
  std::string_view word;

  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, It const& last, Context const& ctx, RContext&, Attribute&) const {
    x3::skip_over(first, last, ctx);
    return match_keyword(first, last, word);
  }
};

// A number with any unary `+`/`-` before it (OpenSCAD writes `-5`, `-inf`, `-nan`). The signs are
// read in a loop, not by recursion, so a long run of them cannot exhaust the stack.
struct signed_number_parser : x3::parser<signed_number_parser> {
  using attribute_type = double;

  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, It const& last, Context const& ctx, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, ctx);
    const char* p = first;
    bool negative = false, has_sign = false;
    while (p != last && (*p == '-' || *p == '+')) {
      negative ^= *p == '-';
      has_sign = true;
      ++p;
      skip_blanks_or_throw(p, last);
    }
    double value;
    if (scan_number(p, last, value)) {
    } else if (match_keyword(p, last, "inf")) {
      value = std::numeric_limits<double>::infinity();
    } else if (match_keyword(p, last, "nan")) {
      value = std::numeric_limits<double>::quiet_NaN();
    } else if (has_sign) {
      throw SyntaxError(p, "expected a number after the sign");
    } else {
      return false;
    }
    attr = negative ? -value : value;
    first = p;
    return true;
  }
};

struct string_parser : x3::parser<string_parser> {
  using attribute_type = std::string;

  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, It const& last, Context const& ctx, RContext&, Attribute& attr) const {
    x3::skip_over(first, last, ctx);
    const char* p = first;
    switch (scan_string(p, last, attr)) {
      case StringScan::kNotAString: return false;
      case StringScan::kOk: first = p; return true;
      case StringScan::kUnterminated:
      case StringScan::kNulByte: break;
    }
    throw SyntaxError(p, "expected '\"'", first, "string");
  }
};

constexpr blanks_parser blanks{};
constexpr here_parser here{};
constexpr open_bracket_parser open_bracket{};
constexpr signed_number_parser signed_number{};
constexpr string_parser string_literal{};
const identifier_parser module_identifier{{}, NameUse::kModule};
const identifier_parser argument_identifier{{}, NameUse::kArgument};
const keyword_parser keyword_true{{}, "true"};
const keyword_parser keyword_false{{}, "false"};
const keyword_parser keyword_undef{{}, "undef"};

// ---- Semantic actions -------------------------------------------------------------------------

OpenVector& innermost_vector(ParseState& s) { return s.open_vectors[s.vector_depth - 1]; }

auto const open_vector = [](auto& ctx) {
  ParseState& s = state_of(ctx);
  const char* opener = x3::_attr(ctx);
  if (s.vector_depth == kMaxVectorDepth)
    throw SyntaxError::plain(opener, "vectors nested deeper than " + std::to_string(kMaxVectorDepth) +
                                          " levels are not supported");
  if (s.open_vectors.size() == s.vector_depth) s.open_vectors.emplace_back();
  OpenVector& v = s.open_vectors[s.vector_depth++];
  v.opener = opener;
  v.first_element = nullptr;
  v.is_range = false;
  v.elements.clear();
};

auto const mark_element = [](auto& ctx) {
  OpenVector& v = innermost_vector(state_of(ctx));
  if (v.elements.empty()) v.first_element = x3::_attr(ctx);
};

auto const push_element = [](auto& ctx) {
  innermost_vector(state_of(ctx)).elements.push_back(std::move(x3::_attr(ctx)));
};

auto const push_number_element = [](auto& ctx) {
  innermost_vector(state_of(ctx)).elements.emplace_back(x3::_attr(ctx));
};

auto const start_range = [](auto& ctx) {
  OpenVector& v = innermost_vector(state_of(ctx));
  if (!v.elements.front().is_number())
    throw SyntaxError(v.first_element, "expected a number (the start of a range)");
  v.is_range = true;
};

// ']': the innermost vector (or range) is complete.
auto const close_vector = [](auto& ctx) {
  ParseState& s = state_of(ctx);
  OpenVector& v = innermost_vector(s);
  if (v.is_range) {
    const auto& e = v.elements;
    s.finished_vector = Value(e.size() == 2 ? Range{e[0].number(), 1, e[1].number()}
                                            : Range{e[0].number(), e[1].number(), e[2].number()});
  } else {
    s.finished_vector = Value(Value::Vector(std::make_move_iterator(v.elements.begin()),
                                            std::make_move_iterator(v.elements.end())));
  }
  v.elements.clear();
  --s.vector_depth;
};

auto const take_vector = [](auto& ctx) { x3::_val(ctx) = std::move(state_of(ctx).finished_vector); };
auto const set_number = [](auto& ctx) { x3::_val(ctx) = Value(x3::_attr(ctx)); };
auto const set_string = [](auto& ctx) { x3::_val(ctx) = Value(std::move(x3::_attr(ctx))); };
auto const set_true = [](auto& ctx) { x3::_val(ctx) = Value(true); };
auto const set_false = [](auto& ctx) { x3::_val(ctx) = Value(false); };
auto const set_undef = [](auto& ctx) { x3::_val(ctx) = Value(); };
auto const move_value = [](auto& ctx) { x3::_val(ctx) = std::move(x3::_attr(ctx)); };

auto const start_argument = [](auto& ctx) {
  state_of(ctx).argument_start = x3::_attr(ctx);
};

auto const name_argument = [](auto& ctx) { state_of(ctx).argument_name = x3::_attr(ctx); };

auto const push_named_argument = [](auto& ctx) {
  ParseState& s = state_of(ctx);
  s.arguments.push_back(Argument{std::string(s.argument_name), std::move(x3::_attr(ctx)),
                                 s.locator.locate(s.argument_start)});
};

auto const push_positional_argument = [](auto& ctx) {
  ParseState& s = state_of(ctx);
  s.arguments.push_back(Argument{{}, std::move(x3::_attr(ctx)), s.locator.locate(s.argument_start)});
};

auto const locate_node = [](auto& ctx) {
  ParseState& s = state_of(ctx);
  s.node->location = s.locator.locate(x3::_attr(ctx));
};

auto const name_node = [](auto& ctx) { state_of(ctx).node->name = x3::_attr(ctx); };

template <Modifier m>
auto const add_modifier = [](auto& ctx) { state_of(ctx).node->modifiers |= m; };

// ---- Rules ------------------------------------------------------------------------------------
// A rule's name is what an error message says was expected where it failed.

inline constexpr char kCloseList[] = "',' or ']'";
inline constexpr char kCloseRangeMiddle[] = "':' or ']'";
inline constexpr char kCloseBracket[] = "']'";

x3::rule<class value_id, Value> const value = "a value";
x3::rule<class vector_id, Value> const vector = "a vector";
x3::rule<class vector_content_id> const vector_content = "a value or ']'";
x3::rule<class list_element_id> const list_element = "a value or ']'";
x3::rule<class close_list_id> const close_list = kCloseList;
x3::rule<class range_number_id> const range_number = "a number";
x3::rule<class range_after_end_id> const range_after_end = kCloseRangeMiddle;
x3::rule<class close_bracket_id> const close_bracket = kCloseBracket;
x3::rule<class named_value_id> const named_value = "a value";
x3::rule<class argument_id> const argument = "an argument";
x3::rule<class arguments_id> const arguments = "an argument or ')'";
x3::rule<class close_arguments_id> const close_arguments = "',' or ')'";
x3::rule<class open_arguments_id> const open_arguments = "'('";
x3::rule<class module_name_id> const module_name = "a module name";
x3::rule<class call_id> const call = "a module call";

auto const value_def = signed_number[set_number]
                     | string_literal[set_string]
                     | keyword_true[set_true]
                     | keyword_false[set_false]
                     | keyword_undef[set_undef]
                     | vector[move_value];

// `[]`, `[,,]`, `[a, b, ...,]`, `[a : end]`, `[a : step : end]`: as parser.y's `primary`. A
// separator is one or more commas; trailing commas are allowed, leading ones only when empty.
auto const vector_def = (open_bracket[open_vector] > vector_content)[take_vector];
// Numbers, by far the most common element, go straight into the vector.
auto const element = here[mark_element] >> (signed_number[push_number_element] | value[push_element]);
auto const list_tail = *(+x3::lit(',') > list_element) > close_list;
auto const range_tail = x3::lit(':')[start_range] > range_number > range_after_end;
auto const vector_content_def = (+x3::lit(',') > close_bracket)
                              | x3::lit(']')[close_vector]
                              | (element >> (range_tail | list_tail));
auto const list_element_def = element | &x3::lit(']');
auto const close_list_def = x3::lit(']')[close_vector];
auto const range_number_def = signed_number[push_number_element];
auto const range_after_end_def = (x3::lit(':') > range_number > close_bracket)
                               | x3::lit(']')[close_vector];
auto const close_bracket_def = x3::lit(']')[close_vector];

// `name = value` or a positional `value`; separators as in vectors, but no trailing comma. A word
// not followed by '=' is read again as a value (`inf`, `true`).
auto const argument_def =
    here[start_argument] >>
    (((argument_identifier[name_argument] >> x3::lit('=')) > named_value)
     | value[push_positional_argument]);
auto const named_value_def = value[push_named_argument];
auto const arguments_def = x3::lit(')') | (argument > *(+x3::lit(',') > argument) > close_arguments);
auto const close_arguments_def = x3::lit(')');
auto const open_arguments_def = x3::lit('(');

auto const modifier = x3::lit('!')[add_modifier<kRoot>]
                    | x3::lit('#')[add_modifier<kHighlight>]
                    | x3::lit('%')[add_modifier<kBackground>]
                    | x3::lit('*')[add_modifier<kDisable>];
auto const module_name_def = here[locate_node] >> module_identifier[name_node];
auto const call_def = *modifier > module_name > open_arguments > arguments;

BOOST_SPIRIT_DEFINE(value, vector, vector_content, list_element, close_list, range_number,
                    range_after_end, close_bracket, named_value, argument, arguments, close_arguments,
                    open_arguments, module_name, call)

// X3's error, as ours; the closers of a vector also name where it was opened.
SyntaxError to_syntax_error(const x3::expectation_failure<const char*>& e, const char* end,
                            const ParseState& s) {
  const char* where = e.where();
  skip_blanks(where, end);  // point at the offending token, not at the blanks before it
  std::string which = e.which();  // a copy: which() returns by value
  SyntaxError error(where, "expected " + which);
  if (s.vector_depth > 0 && (which == kCloseList || which == kCloseRangeMiddle || which == kCloseBracket)) {
    error.opener = s.open_vectors[s.vector_depth - 1].opener;
    error.opened = "vector";
  }
  return error;
}

}  // namespace

void skip_blanks_or_throw(const char*& p, const char* end) {
  if (skip_blanks(p, end) == BlankScan::kUnterminatedComment)
    throw SyntaxError(end, "expected '*/'", p, "comment");
}

bool starts_call(char c) {
  return is_identifier_char(c) || c == '$' || c == '!' || c == '#' || c == '%' || c == '*';
}

void parse_call(const char*& pos, const char* end, ParseState& state, Node& node) {
  state.node = &node;
  state.arguments.clear();
  try {
    x3::phrase_parse(pos, end, x3::with<state_tag>(state)[call], blanks);
  } catch (const x3::expectation_failure<const char*>& e) {
    throw to_syntax_error(e, end, state);
  }
  node.arguments.assign(std::make_move_iterator(state.arguments.begin()),
                        std::make_move_iterator(state.arguments.end()));
}

}  // namespace csgeval::parser
