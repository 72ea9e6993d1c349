// Errors and warnings that point at a place in a `.csg` file: "file:line:col: message".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "parser/ast.hpp"

namespace csgeval {

inline std::string format_diagnostic(const std::string& file, parser::SourceLocation where,
                                     const std::string& message) {
  return file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + message;
}

// Thrown for bad input anywhere in the pipeline; what() is the full "file:line:col: message".
class Error : public std::runtime_error {
 public:
  Error(const std::string& file, parser::SourceLocation where, const std::string& message)
      : std::runtime_error(format_diagnostic(file, where, message)),
        file_(file), where_(where), message_(message) {}
  // For errors that belong to no place in the input (a missing file, an unwritable output).
  explicit Error(const std::string& message) : std::runtime_error(message), message_(message) {}

  const std::string& file() const { return file_; }
  parser::SourceLocation where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  parser::SourceLocation where_;
  std::string message_;
};

// Collects warnings (OpenSCAD prints them and carries on); the CLI prints them to stderr.
class Warnings {
 public:
  void add(const std::string& file, parser::SourceLocation where, const std::string& message) {
    messages_.push_back("WARNING: " + format_diagnostic(file, where, message));
  }
  void add(const std::string& message) { messages_.push_back("WARNING: " + message); }
  // OpenSCAD's ERROR messages after which it goes on (an unusable point, an unknown file format):
  // printed as "ERROR: ...", and not a warning for --hardwarnings.
  void add_error(const std::string& file, parser::SourceLocation where, const std::string& message) {
    messages_.push_back("ERROR: " + format_diagnostic(file, where, message));
  }
  // OpenSCAD's DEPRECATED messages (no location, as it prints them).
  void add_deprecated(const std::string& message) { messages_.push_back("DEPRECATED: " + message); }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

}  // namespace csgeval
