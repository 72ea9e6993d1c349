// Errors and warnings that point at a place in the model: "file:line:col: message". The types
// are the public API's (include/csgeval/diagnostics.hpp); this adds what the stages use to make
// them from a SourceLocation, and the collection the evaluation fills.
#pragma once

#include <string>
#include <vector>

#include "base/source_location.hpp"
#include "csgeval/diagnostics.hpp"

namespace csgeval {

std::string format_diagnostic(const std::string& file, SourceLocation where, const std::string& message);

// The error of bad input at `where` in `file`.
inline Error located_error(const std::string& file, SourceLocation where, const std::string& message) {
  return Error(file, where.line, where.column, message);
}

// Collects warnings (OpenSCAD prints them and carries on); the CLI prints them to stderr.
class Warnings {
 public:
  void add(const std::string& file, SourceLocation where, const std::string& message) {
    push(Warning::Kind::kWarning, file, where, message);
  }
  void add(const std::string& message) { push(Warning::Kind::kWarning, "", {}, message); }
  // OpenSCAD's ERROR messages after which it goes on (an unusable point, an unknown file format):
  // printed as "ERROR: ...", and not a warning for --hardwarnings.
  void add_error(const std::string& file, SourceLocation where, const std::string& message) {
    push(Warning::Kind::kError, file, where, message);
  }
  // OpenSCAD's DEPRECATED messages (no location, as it prints them).
  void add_deprecated(const std::string& message) { push(Warning::Kind::kDeprecated, "", {}, message); }
  // A message of a .scad front end (csgeval's or openscad's), of any kind, at the place it names
  // ("" and {} for none).
  void add_message(Warning::Kind kind, const std::string& file, SourceLocation where, const std::string& message) {
    push(kind, file, where, message);
  }
  // As printed ("WARNING: file:line:col: message"), and as given.
  const std::vector<std::string>& messages() const { return messages_; }
  const std::vector<Warning>& entries() const { return entries_; }
  // One more, as given (a message moved from another list).
  void append(const Warning& w) {
    entries_.push_back(w);
    messages_.push_back(w.text());
  }

 private:
  void push(Warning::Kind kind, const std::string& file, SourceLocation where, const std::string& message) {
    append({kind, file, where.line, where.column, message});
  }
  std::vector<std::string> messages_;
  std::vector<Warning> entries_;
};

}  // namespace csgeval
