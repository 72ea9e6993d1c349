#include "engine/io/format.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <utility>

namespace csgeval::io {

namespace {

constexpr std::array<std::pair<std::string_view, Format>, 9> kNames{{
    {"asciistl", Format::kAsciiStl},
    {"binstl", Format::kBinaryStl},
    {"stl", Format::kAsciiStl},
    {"off", Format::kOff},
    {"obj", Format::kObj},
    {"amf", Format::kAmf},
    {"3mf", Format::kThreeMf},
    {"svg", Format::kSvg},
    {"dxf", Format::kDxf},
}};

}  // namespace

std::optional<Format> format_from_name(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const auto& [n, f] : kNames)
    if (n == lower) return f;
  return std::nullopt;
}

std::optional<Format> format_from_path(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext.size() < 2) return std::nullopt;
  const auto f = format_from_name(std::string_view(ext).substr(1));
  if (f == Format::kBinaryStl) return std::nullopt;  // "binstl" is a format name, not an extension
  return f;
}

std::string_view format_name(Format f) {
  switch (f) {
    case Format::kAsciiStl: return "asciistl";
    case Format::kBinaryStl: return "binstl";
    case Format::kOff: return "off";
    case Format::kObj: return "obj";
    case Format::kAmf: return "amf";
    case Format::kThreeMf: return "3mf";
    case Format::kSvg: return "svg";
    case Format::kDxf: return "dxf";
  }
  return "?";
}

bool is_2d(Format f) { return f == Format::kSvg || f == Format::kDxf; }
bool is_binary(Format f) { return f == Format::kBinaryStl || f == Format::kThreeMf; }

}  // namespace csgeval::io
