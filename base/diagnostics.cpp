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
  return prefix + (file.empty() && line == 0 ? message : format_diagnostic(file, {line, column}, message));
}

}  // namespace csgeval
