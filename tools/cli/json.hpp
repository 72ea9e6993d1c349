// A minimal JSON object writer for the tools' machine-readable output (--stats, meshdiff):
// keys in insertion order, numbers in their shortest exact form, non-finite numbers as null.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/io/number_text.hpp"

namespace csgeval::tools {

class JsonObject {
 public:
  JsonObject& number(std::string_view key, double v) {
    return raw(key, std::isfinite(v) ? std::string(io::NumberText(v).view()) : "null");
  }
  JsonObject& integer(std::string_view key, int64_t v) { return raw(key, std::to_string(v)); }
  JsonObject& boolean(std::string_view key, bool v) { return raw(key, v ? "true" : "false"); }
  JsonObject& string(std::string_view key, std::string_view v) { return raw(key, quoted(v)); }
  JsonObject& object(std::string_view key, const JsonObject& o) { return raw(key, o.text()); }
  // A value already in JSON form (an array, null).
  JsonObject& raw(std::string_view key, const std::string& json) {
    body_ += body_.empty() ? "" : ", ";
    body_ += quoted(key) + ": " + json;
    return *this;
  }
  std::string text() const { return "{" + body_ + "}"; }

  static std::string quoted(std::string_view s) {
    std::string out = "\"";
    for (const unsigned char c : s) {
      if (c == '"' || c == '\\') out += '\\', out += char(c);
      else if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else if (c < 0x20) {
        static const char* hex = "0123456789abcdef";
        out += "\\u00";
        out += hex[c >> 4];
        out += hex[c & 15];
      } else {
        out += char(c);
      }
    }
    return out + "\"";
  }

 private:
  std::string body_;
};

}  // namespace csgeval::tools
