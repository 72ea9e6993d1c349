#include "scad/messages.hpp"

namespace csgeval::scad {

namespace {

const char* prefix(MessageGroup group) {
  switch (group) {
    case MessageGroup::kPlain: return "";
    case MessageGroup::kWarning: return "WARNING: ";
    case MessageGroup::kError: return "ERROR: ";
    case MessageGroup::kTrace: return "TRACE: ";
    case MessageGroup::kDeprecated: return "DEPRECATED: ";
    case MessageGroup::kEcho: return "ECHO: ";
  }
  return "";
}

}  // namespace

void Messages::log(MessageGroup group, Location where, const std::string& document_folder, const std::string& text) {
  // Location::toRelativeString.
  const std::string place = where.none() ? "location unknown"
                                         : "in file " + SourceFiles::relative(files_.path(where.file), document_folder) +
                                               ", line " + std::to_string(where.line);
  if (group == MessageGroup::kDeprecated && !deprecations_.insert(text + place).second) return;
  if (text.empty() && group != MessageGroup::kEcho) return;
  const std::string line = prefix(group) + text + (where.none() ? "" : " " + place);
  if (group == MessageGroup::kWarning || group == MessageGroup::kError || group == MessageGroup::kTrace) {
    std::size_t same = 0;
    while (same < recent_.size() && recent_[recent_.size() - 1 - same] == line) ++same;
    if (same == 5) return;
    recent_.push_back(line);
    if (recent_.size() > 5) recent_.erase(recent_.begin());
  }
  show(line);
  if (hard_warnings_ && group == MessageGroup::kWarning && unwinding == 0) throw HardWarning(text);
}

void Messages::show(const std::string& line) {
  lines_.push_back(line);
  if (sink_) sink_(line);
}

}  // namespace csgeval::scad
