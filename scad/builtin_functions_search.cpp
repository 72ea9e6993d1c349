// search() (func.cc) and the type tests is_undef, is_list, is_num, is_bool, is_string, is_function.
#include <cmath>
#include <cstdint>
#include <string>

#include "scad/builtin_functions.hpp"
#include "scad/utf8.hpp"
#include "scad/value_operators.hpp"

namespace csgeval::scad {

namespace {

// (unsigned int)d as x86-64 code converts it (through a 64-bit integer).
unsigned to_unsigned(double d) {
  if (!(d > -9.2e18 && d < 9.2e18)) return 0;
  return unsigned(uint64_t(int64_t(d)));
}

enum class Match { kNo, kYes, kAbort };

// The matching indices j < n, as OpenSCAD's search loops collect them: the first one alone into
// `out` when per_match is 1, else at most per_match (0: all) into `found`. Returns how many
// matched; a kAbort from `matches` sets `aborted` and stops.
template <class F>
unsigned collect(std::size_t n, F&& matches, unsigned per_match, std::vector<Value>& out, std::vector<Value>& found,
                 bool& aborted) {
  unsigned count = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const Match m = matches(j);
    if (m == Match::kAbort) {
      aborted = true;
      return count;
    }
    if (m == Match::kNo) continue;
    ++count;
    if (per_match == 1) {
      out.push_back(double(j));
      break;
    }
    found.push_back(double(j));
    if (per_match > 1 && count >= per_match) break;
  }
  return count;
}

// search(string, string): for each character to find, where it is in the text.
std::vector<Value> search_text(const std::string& find, const std::string& text, unsigned per_match) {
  std::vector<Value> out;
  const std::size_t find_length = utf8_length(find), text_length = utf8_length(text);
  bool aborted = false;
  for (std::size_t i = 0; i < find_length; ++i) {
    const uint32_t wanted = utf8_decode(find, utf8_offset(find, i));
    std::vector<Value> found;
    collect(text_length, [&](std::size_t j) { return utf8_decode(text, utf8_offset(text, j)) == wanted ? Match::kYes : Match::kNo; },
            per_match, out, found, aborted);
    if (per_match == 0 || per_match > 1) out.push_back(std::move(found));
  }
  return out;
}

// The first character of a value's text (what OpenSCAD compares a string's characters with).
uint32_t first_character(const Value& v) {
  const std::string s = v.to_string();
  return s.empty() ? 0 : utf8_decode(s, 0);
}

// search(string, table): each character against column `column` of the table's rows.
std::vector<Value> search_rows(Interpreter& in, Context* call, const std::string& find, const std::vector<Value>& table,
                               unsigned per_match, unsigned column) {
  std::vector<Value> out;
  const std::size_t find_length = utf8_length(find);
  bool aborted = false;
  for (std::size_t i = 0; i < find_length; ++i) {
    const std::size_t at = utf8_offset(find, i);
    const uint32_t wanted = utf8_decode(find, at);
    std::vector<Value> found;
    const unsigned matches = collect(table.size(), [&](std::size_t j) {
      const auto& row = table[j].vector();
      if (row.size() <= column) {
        in.warn(call->location, in.builtin_root.get(),
                "Invalid entry in search vector at index " + std::to_string(j) +
                    ", required number of values in the entry: " + std::to_string(column + 1) +
                    ". Invalid entry: " + table[j].to_echo_string());
        return Match::kAbort;
      }
      return first_character(row[column]) == wanted ? Match::kYes : Match::kNo;
    }, per_match, out, found, aborted);
    if (aborted) return {};
    if (matches == 0)
      in.warn(call->location, in.builtin_root.get(), "search term not found: \"" + utf8_char_at(find, at) + "\"");
    if (per_match == 0 || per_match > 1) out.push_back(std::move(found));
  }
  return out;
}

bool row_matches(const Value& wanted, const Value& row, unsigned column) {
  return (column == 0 && equal(wanted, row).truthy()) ||
         (column < row.vector().size() && equal(wanted, row.vector()[column]).truthy());
}

Value search(Interpreter& in, Context* call) {
  const std::size_t n = in.argument_count(call);
  if (n < 2) {
    warn_argument_count(in, call, "search");
    return Value();
  }
  const Value find = in.argument(call, 0);
  const Value table = in.argument(call, 1);
  const unsigned per_match = n > 2 ? to_unsigned(in.argument(call, 2).as_number()) : 1;
  const unsigned column = n > 3 ? to_unsigned(in.argument(call, 3).as_number()) : 0;
  std::vector<Value> out;
  if (find.is_number()) {
    unsigned matches = 0;
    const auto& rows = table.vector();
    for (std::size_t j = 0; j < rows.size(); ++j) {
      if (!row_matches(find, rows[j], column)) continue;
      out.push_back(double(j));
      if (per_match != 0 && ++matches >= per_match) break;
    }
  } else if (find.is_string()) {
    out = table.is_string() ? search_text(find.string(), table.string(), per_match)
                            : search_rows(in, call, find.string(), table.vector(), per_match, column);
  } else if (find.is_vector()) {
    bool aborted = false;
    for (const Value& wanted : find.vector()) {
      std::vector<Value> found;
      const auto& rows = table.vector();
      const unsigned matches = collect(rows.size(), [&](std::size_t j) {
        return row_matches(wanted, rows[j], column) ? Match::kYes : Match::kNo;
      }, per_match, out, found, aborted);
      if (per_match == 1 && matches == 0) out.push_back(std::move(found));
      if (per_match == 0 || per_match > 1) out.push_back(std::move(found));
    }
  } else {
    return Value();
  }
  return out;
}

template <bool (*Test)(const Value&)>
Value type_test(Interpreter& in, Context* call, const char* name) {
  if (in.argument_count(call) != 1) {
    warn_argument_count(in, call, name);
    return Value();
  }
  return Test(in.argument(call, 0));
}

bool list_test(const Value& v) { return v.is_vector(); }
bool number_test(const Value& v) { return v.is_number() && !std::isnan(v.number()); }
bool bool_test(const Value& v) { return v.is_bool(); }
bool string_test(const Value& v) { return v.is_string(); }
bool function_test(const Value& v) { return v.is_function(); }

Value is_list(Interpreter& in, Context* call) { return type_test<list_test>(in, call, "is_list"); }
Value is_num(Interpreter& in, Context* call) { return type_test<number_test>(in, call, "is_num"); }
Value is_bool(Interpreter& in, Context* call) { return type_test<bool_test>(in, call, "is_bool"); }
Value is_string(Interpreter& in, Context* call) { return type_test<string_test>(in, call, "is_string"); }
Value is_function(Interpreter& in, Context* call) { return type_test<function_test>(in, call, "is_function"); }

// is_undef(name) looks the name up without the unknown-variable warning.
Value is_undef(Interpreter& in, Context* call) {
  if (in.argument_count(call) != 1) {
    warn_argument_count(in, call, "is_undef");
    return Value();
  }
  const Expression* e = (*call->arguments)[0].expr.get();
  if (e && e->kind == ExprKind::kLookup) return in.lookup(call, as<LookupExpr>(*e).name, true, e->location).is_undef();
  return in.argument(call, 0).is_undef();
}

}  // namespace

extern const FunctionEntry kTypeFunctions[] = {
    {"search", search},       {"is_undef", is_undef},   {"is_list", is_list},         {"is_num", is_num},
    {"is_bool", is_bool},     {"is_string", is_string}, {"is_function", is_function}, {nullptr, nullptr},
};

}  // namespace csgeval::scad
