// The statement level of the grammar (parser.y: input, statement, child_statement), read by a loop
// over an explicit stack of open statements, so that nesting depth costs heap, not call stack. Each
// call is read by the X3 grammar (grammar.cpp).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "parser/grammar.hpp"
#include "parser/identifier.hpp"
#include "parser/parse.hpp"
#include "parser/syntax_error.hpp"

namespace csgeval::parser {
namespace {

// A statement whose end has not been read yet.
struct OpenStatement {
  enum Kind : uint8_t {
    kBlock,        // `name(args) {`: statements up to '}' are its children
    kSingleChild,  // `name(args) child`: the next statement is its only child
    kBareBlock,    // `{` alone: its statements belong to the enclosing scope
  };
  Kind kind;
  Node node;           // unused for kBareBlock
  const char* opener;  // the '{', or the call for kSingleChild
  // For kBareBlock: index of the open statement whose children it adds to, -1 for the top level.
  std::ptrdiff_t scope;
};

class StatementReader {
 public:
  StatementReader(const char* begin, const char* end) : pos_(begin), end_(end), state_(begin) {}

  std::vector<Node> read() {
    while (true) {
      skip_blanks_or_throw(pos_, end_);
      if (pos_ == end_) {
        if (!open_.empty()) throw unclosed();
        return std::move(roots_);
      }
      char c = *pos_;
      bool wants_child = !open_.empty() && open_.back().kind == OpenStatement::kSingleChild;
      if (wants_child && !starts_call(c))
        throw SyntaxError(pos_, "expected ';', '{' or a module call");
      if (c == ';') {
        ++pos_;  // an empty statement
      } else if (c == '{') {
        open(OpenStatement{OpenStatement::kBareBlock, {}, pos_, current_scope()}, pos_);
        ++pos_;
      } else if (c == '}') {
        close_block();
      } else if (starts_call(c)) {
        read_call();
      } else {
        throw SyntaxError(pos_, open_.empty() ? "expected a statement" : "expected a statement or '}'");
      }
    }
  }

  Locator& locator() { return state_.locator; }

 private:
  void read_call() {
    Node node;
    const char* start = pos_;
    parse_call(pos_, end_, state_, node);
    if (pos_ != end_ && *pos_ == ';') {
      ++pos_;
      attach(std::move(node));
    } else if (pos_ != end_ && *pos_ == '{') {
      open(OpenStatement{OpenStatement::kBlock, std::move(node), pos_, 0}, start);
      ++pos_;
    } else {
      open(OpenStatement{OpenStatement::kSingleChild, std::move(node), start, 0}, start);
    }
  }

  // `start`: where the statement begins, for the error when it nests too deep.
  void open(OpenStatement&& statement, const char* start) {
    if (open_.size() == kMaxStatementDepth)
      throw SyntaxError::plain(start, "statements nested deeper than " +
                                                      std::to_string(kMaxStatementDepth) +
                                                      " levels are not supported");
    open_.push_back(std::move(statement));
  }

  void close_block() {
    if (open_.empty()) throw SyntaxError(pos_, "expected a statement");
    ++pos_;
    OpenStatement& top = open_.back();
    if (top.kind == OpenStatement::kBareBlock) {
      open_.pop_back();
      return;
    }
    Node node = std::move(top.node);
    open_.pop_back();
    attach(std::move(node));
  }

  // Where the statements read now go: the open statement's index, or -1 for the top level.
  std::ptrdiff_t current_scope() const {
    if (open_.empty()) return -1;
    const OpenStatement& top = open_.back();
    return top.kind == OpenStatement::kBareBlock ? top.scope : std::ptrdiff_t(open_.size() - 1);
  }

  // A complete statement joins its scope; a single-child parent it completes joins its own, etc.
  void attach(Node&& node) {
    while (!open_.empty() && open_.back().kind == OpenStatement::kSingleChild) {
      open_.back().node.children.push_back(std::move(node));
      node = std::move(open_.back().node);
      open_.pop_back();
    }
    std::ptrdiff_t scope = current_scope();
    (scope < 0 ? roots_ : open_[scope].node.children).push_back(std::move(node));
  }

  SyntaxError unclosed() const {
    const OpenStatement& top = open_.back();
    if (top.kind == OpenStatement::kSingleChild)
      return SyntaxError(pos_, "expected ';', '{' or a module call");
    std::string what = top.kind == OpenStatement::kBlock ? "block of '" + top.node.name + "'" : "block";
    return SyntaxError(pos_, "expected '}'", top.opener, what);
  }

  const char* pos_;
  const char* end_;
  ParseState state_;
  std::vector<OpenStatement> open_;
  std::vector<Node> roots_;
};

// What is at `p`, for "found ...": a word, a character, a byte, or the end of the file.
std::string describe_found(const char* p, const char* end) {
  if (p == end) return "end of file";
  auto byte = static_cast<unsigned char>(*p);
  if (byte == 0) return "a NUL byte";
  if (is_identifier_char(*p) || *p == '$') {
    const char* q = p + 1;
    while (q != end && q - p < 40 && is_identifier_char(*q)) ++q;
    return "'" + std::string(p, q) + "'";
  }
  if (byte > 0x20 && byte < 0x7F) return std::string("'") + *p + "'";
  char hex[16];
  std::snprintf(hex, sizeof hex, "byte 0x%02X", byte);
  return hex;
}

std::string location_text(SourceLocation where) {
  return std::to_string(where.line) + ":" + std::to_string(where.column);
}

Error to_error(const SyntaxError& e, Locator& locator, const char* end, const std::string& file) {
  std::string message = e.message;
  if (e.opener) message += " to close the " + e.opened + " opened at " + location_text(locator.locate(e.opener));
  if (e.describe_found) message += ", found " + describe_found(e.where, end);
  return located_error(file, locator.locate(e.where), message);
}

}  // namespace

Ast parse(std::string_view text, const std::string& file_name) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  StatementReader reader(begin, end);
  try {
    // OpenSCAD stops reading at a NUL byte; text with one is not a .csg file.
    if (const void* nul = text.empty() ? nullptr : std::memchr(begin, '\0', text.size()))
      throw SyntaxError::plain(static_cast<const char*>(nul),
                               "expected text, found a NUL byte (a binary file?)");
    return Ast{file_name, reader.read()};
  } catch (const SyntaxError& e) {
    throw to_error(e, reader.locator(), end, file_name);
  }
}

}  // namespace csgeval::parser
