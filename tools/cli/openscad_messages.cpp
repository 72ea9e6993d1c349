#include "tools/cli/openscad_messages.hpp"

#include <cstdio>
#include <string_view>

namespace csgeval::tools {

namespace {

// printutils.cc's getGroupName, each followed by ": " in Message::str().
constexpr std::string_view kGroups[] = {"WARNING", "ERROR",       "FONT-WARNING", "EXPORT-WARNING", "EXPORT-ERROR",
                                        "PARSER-ERROR", "TRACE", "DEPRECATED",   "ECHO"};

std::string_view group_of(const std::string& text) {
  for (std::string_view g : kGroups)
    if (text.size() > g.size() + 1 && text.compare(0, g.size(), g) == 0 && text[g.size()] == ':' &&
        text[g.size() + 1] == ' ')
      return g;
  return {};
}

}  // namespace

void OpenscadMessages::line(const std::string& text) {
  const std::string_view group = group_of(text);
  if (group == "WARNING") saw_warning_ = true;
  if (quiet_ && group != "ERROR") return;
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

}  // namespace csgeval::tools
