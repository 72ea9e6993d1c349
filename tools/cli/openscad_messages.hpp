// openscad's messages, passed on as openscad prints them: one "GROUP: text" line per message
// (ECHO, WARNING, ERROR, TRACE, DEPRECATED, ...; a line without one is a message of group None,
// as "Can't parse file 'x.scad'!"). With -q only ERROR messages, as OpenSCAD 2021.01's PRINT_NOCACHE filters them
// (printutils.cc: `!OpenSCAD::quiet || group == Error`). csgeval filters them itself rather than
// passing -q on, so that --hardwarnings still sees a warning that -q hides.
#pragma once

#include <string>

namespace csgeval::tools {

class OpenscadMessages {
 public:
  explicit OpenscadMessages(bool quiet) : quiet_(quiet) {}
  // One line of openscad's output: printed on stderr unless -q hides it.
  void line(const std::string& text);
  // True once a WARNING message was seen (printed or not): --hardwarnings stops there.
  bool saw_warning() const { return saw_warning_; }

 private:
  bool quiet_;
  bool saw_warning_ = false;
};

}  // namespace csgeval::tools
