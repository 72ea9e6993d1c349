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

namespace {

// A message's text without the place OpenSCAD appends to it, and that place (file "" and line 0
// when it names none).
struct PlacedMessage {
  std::string text, file;
  uint32_t line = 0;
};

PlacedMessage split_place(const std::string& message) {
  // Message::str(): "<text> in file <file>, line <n>" (a comma before "in" in some messages).
  const size_t in = message.rfind(" in file ");
  const size_t comma = in == std::string::npos ? in : message.find(", line ", in);
  if (comma == std::string::npos) return {message, "", 0};
  const std::string number = message.substr(comma + 7);
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) return {message, "", 0};
  const size_t end = in > 0 && message[in - 1] == ',' ? in - 1 : in;
  return {message.substr(0, end), message.substr(in + 9, comma - in - 9), uint32_t(std::stoul(number))};
}

}  // namespace

void OpenscadMessages::line(const std::string& text) {
  const std::string_view group = message_group(text);
  if (group == "WARNING") saw_warning_ = true;
  if (collect_) {
    const Warning::Kind kind = kind_of(group);
    if (kind == Warning::Kind::kEcho) return collect_->add_message(kind, "", {}, text);
    const PlacedMessage m = split_place(text.substr(group.size() + 2));
    collect_->add_message(kind, m.file, {m.line, 0}, m.text);
    return;
  }
  if (quiet_ && group != "ERROR") return;
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

}  // namespace csgeval::frontend
