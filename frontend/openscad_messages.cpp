#include "frontend/openscad_messages.hpp"

#include <cstdio>
#include <string_view>

namespace csgeval::frontend {

namespace {

// printutils.cc's getGroupName, each followed by ": " in Message::str().
constexpr std::string_view kGroups[] = {"WARNING", "ERROR",       "FONT-WARNING", "EXPORT-WARNING", "EXPORT-ERROR",
                                        "PARSER-ERROR", "TRACE", "DEPRECATED",   "ECHO"};

}  // namespace

Warning::Kind kind_of(std::string_view group) {
  if (group == "WARNING" || group == "FONT-WARNING" || group == "EXPORT-WARNING") return Warning::Kind::kWarning;
  if (group == "ERROR" || group == "EXPORT-ERROR" || group == "PARSER-ERROR") return Warning::Kind::kError;
  if (group == "DEPRECATED") return Warning::Kind::kDeprecated;
  return Warning::Kind::kEcho;
}

std::string_view message_group(const std::string& text) {
  for (std::string_view g : kGroups)
    if (text.size() > g.size() + 1 && text.compare(0, g.size(), g) == 0 && text[g.size()] == ':' &&
        text[g.size() + 1] == ' ')
      return g;
  return {};
}

void OpenscadMessages::line(const std::string& text) {
  const std::string_view group = message_group(text);
  if (group == "WARNING") saw_warning_ = true;
  if (collect_) {
    const Warning::Kind kind = kind_of(group);
    collect_->add_unplaced(kind, kind == Warning::Kind::kEcho ? text : text.substr(group.size() + 2));
    return;
  }
  if (quiet_ && group != "ERROR") return;
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

}  // namespace csgeval::frontend
