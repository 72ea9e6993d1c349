#include "base/diagnostics.hpp"

namespace csgeval {

std::string format_diagnostic(const std::string& file, SourceLocation where, const std::string& message) {
  return file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + message;
}

Error::Error(std::string file, uint32_t line, uint32_t column, const std::string& message)
    : std::runtime_error(format_diagnostic(file, {line, column}, message)),
      file_(std::move(file)), line_(line), column_(column), message_(message) {}

Error::Error(const std::string& message) : std::runtime_error(message), message_(message) {}

Error::~Error() = default;

std::string Warning::text() const {
  const char* prefix = kind == Kind::kError ? "ERROR: " : kind == Kind::kDeprecated ? "DEPRECATED: "
                       : kind == Kind::kEcho ? "" : "WARNING: ";
  if (file.empty() && line == 0) return prefix + message;
  // OpenSCAD's messages name a line only ("in file F, line N"): "file:line: message".
  if (column == 0) return prefix + file + ":" + std::to_string(line) + ": " + message;
  return prefix + format_diagnostic(file, {line, column}, message);
}

}  // namespace csgeval
