// openscad's messages, passed on as openscad prints them: one "GROUP: text" line per message
// (ECHO, WARNING, ERROR, TRACE, DEPRECATED, ...; a line without one is a message of group None,
// as "Can't parse file 'x.scad'!"). With -q only ERROR messages, as OpenSCAD 2021.01's PRINT_NOCACHE filters them
// (printutils.cc: `!OpenSCAD::quiet || group == Error`). csgeval filters them itself rather than
// passing -q on, so that --hardwarnings still sees a warning that -q hides.
#pragma once

#include <string>
#include <string_view>

#include "base/diagnostics.hpp"

namespace csgeval::frontend {

// The group of one line ("WARNING", "ECHO", ...; "" for a line without one).
std::string_view message_group(const std::string& text);
// The kind of the library's Warning for a group.
Warning::Kind kind_of(std::string_view group);

class OpenscadMessages {
 public:
  // Lines are printed on stderr (unless -q hides them), or, with `collect`, added to it (the
  // library's warnings: WARNING, ERROR and DEPRECATED lines, at the line they name; the others,
  // ECHO and TRACE among them, as OpenSCAD's output: Warning::Kind::kEcho).
  explicit OpenscadMessages(bool quiet, Warnings* collect = nullptr) : quiet_(quiet), collect_(collect) {}
  // One line of openscad's output.
  void line(const std::string& text);
  // True once a WARNING message was seen (printed or not): --hardwarnings stops there.
  bool saw_warning() const { return saw_warning_; }

 private:
  bool quiet_;
  Warnings* collect_;
  bool saw_warning_ = false;
};

}  // namespace csgeval::frontend
