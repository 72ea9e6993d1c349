// Output formats, named as OpenSCAD's --export-format names them (export.h), plus OBJ.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace csgeval::io {

enum class Format : uint8_t { kAsciiStl, kBinaryStl, kOff, kObj, kAmf, kThreeMf, kSvg, kDxf };

// "stl" and "asciistl" (OpenSCAD 2021's default .stl is ASCII), "binstl", "off", "obj", "amf",
// "3mf", "svg", "dxf"; case-insensitive. nullopt for anything else.
std::optional<Format> format_from_name(std::string_view name);
// By the file's extension (".stl" -> ASCII STL).
std::optional<Format> format_from_path(const std::filesystem::path& path);
std::string_view format_name(Format f);
bool is_2d(Format f);       // SVG, DXF: for a 2D result
bool is_binary(Format f);   // binary STL, 3MF (a zip archive)

}  // namespace csgeval::io
