// OpenSCAD's console messages (printutils.cc): "ECHO: ...", "WARNING: ... in file F, line N",
// "ERROR: ...", "TRACE: called by ...", "DEPRECATED: ...", with OpenSCAD's rules for what is shown:
// a warning, error or trace equal to each of the 5 previous ones is dropped; a deprecation is shown
// once per text and place; with hard warnings the first warning stops the evaluation.
#pragma once

#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "scad/source_files.hpp"
#include "scad/syntax.hpp"

namespace csgeval::scad {

enum class MessageGroup { kPlain, kWarning, kError, kTrace, kDeprecated, kEcho };

// Thrown by a warning under --hardwarnings (OpenSCAD's HardWarningException).
struct HardWarning : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Messages {
 public:
  explicit Messages(const SourceFiles& files) : files_(files) {}

  // `document_folder` is the folder the location's file name is printed relative to.
  void log(MessageGroup group, Location where, const std::string& document_folder, const std::string& text);
  void echo(const std::string& text) { log(MessageGroup::kEcho, Location{}, "", text); }

  const std::vector<std::string>& lines() const { return lines_; }
  void set_hard_warnings(bool on) { hard_warnings_ = on; }
  // Called with each shown line as it is shown (the CLI prints them as they come).
  void set_sink(std::function<void(const std::string&)> sink) { sink_ = std::move(sink); }
  // While > 0, a warning under hard warnings does not throw (OpenSCAD prints traces and
  // messages in exception handlers, where its check `std::current_exception()` holds).
  int unwinding = 0;

 private:
  void show(const std::string& line);

  const SourceFiles& files_;
  std::vector<std::string> lines_;
  std::vector<std::string> recent_;  // the last shown warnings, errors and traces (at most 5)
  std::set<std::string> deprecations_;
  std::function<void(const std::string&)> sink_;
  bool hard_warnings_ = false;
};

}  // namespace csgeval::scad
