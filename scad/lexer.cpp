#include "scad/lexer.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "scad/source_files.hpp"
#include "parser/string_literal.hpp"
#include "scad/utf8.hpp"

namespace csgeval::scad {

namespace {

bool is_digit(int c) { return c >= '0' && c <= '9'; }
bool is_word_char(int c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || is_digit(c) || c == '_';
}
bool is_hex(int c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

struct Keyword {
  std::string_view word;
  int token;
};
constexpr Keyword kKeywords[] = {
    {"module", kModule}, {"function", kFunction}, {"if", kIf},       {"else", kElse},
    {"let", kLet},       {"assert", kAssert},     {"echo", kEcho},   {"for", kFor},
    {"each", kEach},     {"true", kTrue},         {"false", kFalse}, {"undef", kUndef},
};

// The length of the number token at `s` (lexer.l: {D}+{E}? | {D}*\.{D}+{E}? | {D}+\.{D}*{E}?).
std::size_t number_length(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && is_digit(s[i])) ++i;
  const std::size_t whole = i;
  std::size_t fraction = 0;
  if (i < s.size() && s[i] == '.') {
    std::size_t j = i + 1;
    while (j < s.size() && is_digit(s[j])) ++j;
    fraction = j - i - 1;
    if (whole > 0 || fraction > 0) i = j;
  }
  if (whole == 0 && fraction == 0) return 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    std::size_t digits = j;
    while (digits < s.size() && is_digit(s[digits])) ++digits;
    if (digits > j) i = digits;
  }
  return i;
}

std::size_t word_length(std::string_view s) {
  std::size_t i = (!s.empty() && s[0] == '$') ? 1 : 0;
  const std::size_t start = i;
  while (i < s.size() && is_word_char(s[i])) ++i;
  return i == start ? 0 : i;
}

}  // namespace

Lexer::Lexer(SourceFiles& files, uint32_t main_file, std::string text, LexerCallbacks callbacks)
    : files_(files), callbacks_(std::move(callbacks)) {
  // OpenSCAD reads its buffer up to the first NUL byte.
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) text.resize(nul);
  buffers_.push_back(Buffer{main_file, std::move(text)});
}

int Lexer::peek(std::size_t ahead) {
  const Buffer& b = buffers_.back();
  return b.pos + ahead < b.text.size() ? (unsigned char)b.text[b.pos + ahead] : -1;
}

void Lexer::advance(std::size_t n) {
  top().pos += n;
  top().column += uint32_t(n);
}

void Lexer::newline_outside_strings(char c) {
  // lexer.l's [\n\r] rule: a line for the parser's locations either way; yylineno counts '\n'.
  Buffer& b = top();
  ++b.pos;
  ++b.line;
  b.column = 1;
  if (c == '\n') ++flex_line_;
}

// Skips blanks and comments. False (with `error` set) on an unterminated comment.
bool Lexer::skip_blanks_and_comments(Lexeme& error) {
  while (true) {
    const int c = peek();
    if (c == ' ' || c == '\t') {
      advance(1);
    } else if (c == '\n' || c == '\r') {
      newline_outside_strings(char(c));
    } else if (c == '/' && peek(1) == '/') {
      advance(2);
      while (true) {
        while (peek() != -1 && peek() != '\n') advance(1);
        // An included file ending in a line comment: flex's end-of-file rule returns to the
        // includer still in the comment, which then runs to the end of the includer's line.
        if (peek() != -1 || buffers_.size() == 1) break;
        buffers_.pop_back();
        flex_line_ = top().line;
      }
      if (peek() == '\n') {
        ++top().pos, ++top().line, top().column = 1;
        ++flex_line_;
      }
    } else if (c == '/' && peek(1) == '*') {
      advance(2);
      while (!(peek() == '*' && peek(1) == '/')) {
        if (peek() == -1) {
          error.token = kError;
          error.location = error.end = here();
          error.error_line = flex_line_;
          if (callbacks_.error) callbacks_.error("Unterminated comment", top().file, flex_line_);
          return false;
        }
        if (peek() == '\n') {
          ++top().pos, ++top().line, top().column = 1;
          ++flex_line_;
        } else {
          advance(1);
        }
      }
      advance(2);
    } else if (c == 0xC2 || c == 0xA0) {
      // [\xc2\xa0]+ unless {UNICODE}+ matches longer (then it is an error token, not blanks).
      std::size_t blanks = 0;
      while (peek(blanks) == 0xC2 || peek(blanks) == 0xA0) ++blanks;
      const std::string_view rest(top().text.data() + top().pos, top().text.size() - top().pos);
      if (utf8_run_length(rest) > blanks) return true;
      advance(blanks);
    } else {
      return true;
    }
  }
}

Lexeme Lexer::next() {
  while (true) {
    Lexeme out;
    if (!skip_blanks_and_comments(out)) return out;
    out.location = here();
    if (peek() == -1) {
      if (buffers_.size() == 1) {
        out.token = kEnd;
        out.end = out.location;
        out.error_line = flex_line_;
        return out;
      }
      // The end of an included file: back to the includer (yylineno from its parser line).
      buffers_.pop_back();
      flex_line_ = top().line;
      continue;
    }
    const int c = peek();
    const std::string_view rest(top().text.data() + top().pos, top().text.size() - top().pos);
    if (rest.starts_with("include") || rest.starts_with("use")) {
      const bool is_include = rest.starts_with("include");
      if (scan_include_or_use(out, is_include ? 7 : 3, is_include)) {
        if (out.token == kUse || out.token == kError) return out;
        continue;  // an include: its tokens come next
      }
    }
    if (c == '"') {
      scan_string(out);
    } else if (c == 3) {
      advance(1);
      out.token = kEot;
    } else if (is_word_char(c) || c == '$' || c == '.') {
      scan_word_or_number(out);
      if (out.token == kEnd) continue;  // a number that overflows: flex returns no token
    } else if (c >= 0x80 && utf8_run_length(rest) > 0) {
      advance(utf8_run_length(rest));
      out.token = kError;
    } else {
      scan_operator(out);
    }
    if (out.end.line == 0) out.end = {top().file, top().line, top().column - 1};
    out.error_line = flex_line_;
    return out;
  }
}

// `include[ \t\r\n]*<` or `use[ \t\r\n]*<`; false when the word is just an identifier.
bool Lexer::scan_include_or_use(Lexeme& out, std::size_t word, bool is_include) {
  std::size_t i = word;
  while (peek(i) == ' ' || peek(i) == '\t' || peek(i) == '\r' || peek(i) == '\n') ++i;
  if (peek(i) != '<') return false;
  for (std::size_t k = 0; k < i; ++k) {
    // yylineno counts the newlines the pattern matched; the parser's lines do not.
    if (peek() == '\n') ++flex_line_;
    advance(1);
  }
  advance(1);  // '<'
  std::string path;
  while (peek() != '>') {
    if (peek() == -1) {
      out.token = kError;
      out.location = out.end = here();
      out.error_line = flex_line_;
      if (callbacks_.error)
        callbacks_.error(is_include ? "Unterminated include statement" : "Unterminated use statement", top().file,
                         flex_line_);
      return true;
    }
    const int c = peek();
    if (c == '\n') ++flex_line_;
    if (c != '\t' && c != '\r' && c != '\n') path += char(c);
    advance(1);
  }
  advance(1);  // '>'
  if (is_include) {
    include_file(path);
    out.token = kEnd;
  } else {
    out.token = kUse;
    out.text = path;
    out.end = {top().file, top().line, top().column - 1};
    out.error_line = flex_line_;
  }
  return true;
}

void Lexer::include_file(const std::string& local_path) {
  const std::string folder = std::filesystem::path(files_.path(top().file)).parent_path().string();
  std::vector<std::string> open;
  for (std::size_t i = 1; i < buffers_.size(); ++i) open.push_back(files_.path(buffers_[i].file));
  const std::string full = callbacks_.resolve_include ? callbacks_.resolve_include(folder, local_path, open) : "";
  std::string text;
  bool readable = !full.empty();
  if (readable) {
    try {
      text = callbacks_.read_file(full);
    } catch (...) {
      readable = false;
    }
  }
  if (!readable) {
    if (callbacks_.include_not_found) callbacks_.include_not_found(local_path);
    return;
  }
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) text.resize(nul);
  buffers_.push_back(Buffer{files_.add(full), std::move(text)});
  flex_line_ = 1;
}

void Lexer::scan_word_or_number(Lexeme& out) {
  const std::string_view rest(top().text.data() + top().pos, top().text.size() - top().pos);
  const std::size_t number = number_length(rest), word = word_length(rest);
  if (number == 0 && word == 0) {  // a lone '.' or '$'
    scan_operator(out);
    return;
  }
  if (number >= word) {
    const std::string text(rest.substr(0, number));
    advance(number);
    errno = 0;
    const double value = std::strtod(text.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(value)) {
      out.token = kEnd;  // boost::lexical_cast fails: the token is dropped
      return;
    }
    out.token = kNumber;
    out.number = value;
    return;
  }
  out.text.assign(rest.substr(0, word));
  advance(word);
  out.token = kIdentifier;
  for (const Keyword& k : kKeywords)
    if (out.text == k.word) out.token = k.token;
}

bool Lexer::scan_operator(Lexeme& out) {
  const int c = peek(), d = peek(1);
  struct Pair {
    char a, b;
    int token;
  };
  static constexpr Pair kPairs[] = {{'<', '=', kLessEqual}, {'>', '=', kGreaterEqual}, {'=', '=', kEqualEqual},
                                    {'!', '=', kNotEqual},  {'&', '&', kAndAnd},       {'|', '|', kOrOr}};
  for (const Pair& p : kPairs)
    if (c == p.a && d == p.b) {
      advance(2);
      out.token = p.token;
      return true;
    }
  advance(1);
  out.token = c;
  return true;
}

}  // namespace csgeval::scad

namespace csgeval::scad {

// lexer.l's cond_string.
void Lexer::scan_string(Lexeme& out) {
  advance(1);
  std::string& s = out.text;
  while (true) {
    const int c = peek();
    if (c == -1) {
      out.token = kError;
      out.end = here();
      if (callbacks_.error) callbacks_.error("Unterminated string", top().file, flex_line_);
      return;
    }
    if (c == '"') {
      advance(1);
      out.token = kString;
      return;
    }
    if (c == '\n') {  // dropped, but a line for both counts
      ++top().pos, ++top().line, top().column = 1;
      ++flex_line_;
      continue;
    }
    if (c != '\\') {
      s += char(c);
      advance(1);
      continue;
    }
    const int e = peek(1);
    const char simple = e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e == '\\' ? '\\' : e == '"' ? '"' : 0;
    if (simple) {
      s += simple;
      advance(2);
    } else if (e == 'x' && peek(2) >= '0' && peek(2) <= '7' && is_hex(peek(3))) {
      const char hex[3] = {char(peek(2)), char(peek(3)), 0};
      const unsigned long v = std::strtoul(hex, nullptr, 16);
      s += v == 0 ? ' ' : char(v);
      advance(4);
    } else if ((e == 'u' || e == 'U') && [&] {
                 const std::size_t digits = e == 'u' ? 4 : 6;
                 for (std::size_t k = 0; k < digits; ++k)
                   if (!is_hex(peek(2 + k))) return false;
                 return true;
               }()) {
      const std::size_t digits = e == 'u' ? 4 : 6;
      const std::string hex(top().text, top().pos + 2, digits);
      const uint32_t code = uint32_t(std::strtoul(hex.c_str(), nullptr, 16));
      parser::append_code_point(s, long(code));
      advance(2 + digits);
    } else {
      advance(1);  // flex's default rule takes the lone backslash; what follows is ordinary text
    }
  }
}

}  // namespace csgeval::scad
