// csgeval's public error and warning types (included by <csgeval/csgeval.hpp>; see there).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace csgeval {

// The one exception csgeval throws, for bad input (with the place in the model) and for anything
// else that stops an evaluation (a missing file, an unwritable output, an internal failure, which
// says so). what() is "file:line:column: message", or the message alone when no place applies.
class Error : public std::runtime_error {
 public:
  Error(std::string file, uint32_t line, uint32_t column, const std::string& message);
  explicit Error(const std::string& message);
  ~Error() override;

  const std::string& file() const noexcept { return file_; }  // "" when no place applies
  uint32_t line() const noexcept { return line_; }             // 1-based; 0 when no place applies
  uint32_t column() const noexcept { return column_; }         // 1-based, in bytes
  const std::string& message() const noexcept { return message_; }  // without the place

 private:
  std::string file_;
  uint32_t line_ = 0, column_ = 0;
  std::string message_;
};

// A message after which the evaluation went on, as OpenSCAD 2021.01 goes on after it.
struct Warning {
  enum class Kind : uint8_t {
    kWarning,     // OpenSCAD's WARNING (an error under Options::strict)
    kError,       // OpenSCAD's ERROR that does not stop the run (a node left empty)
    kDeprecated,  // OpenSCAD's DEPRECATED notice
    kEcho,        // the other output of openscad converting a .scad (ECHO, TRACE, ...)
  };
  Kind kind = Kind::kWarning;
  std::string file;  // "" when the message points at no place
  uint32_t line = 0, column = 0;  // 1-based; 0 when unknown (a .scad's messages name a line only)
  std::string message;

  // "WARNING: file:line:column: message" as csgeval prints it ("file:line: message" without a
  // column; kEcho: the message alone).
  std::string text() const;
};

}  // namespace csgeval
