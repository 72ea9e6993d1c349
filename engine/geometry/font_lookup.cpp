// Font lookup as OpenSCAD 2021.01's FontCache: its own fontconfig configuration (the system
// configuration, plus ~/.fonts and OPENSCAD_FONT_PATH as application font folders), a pattern
// parsed with FcNameParse, asked for outline and scalable faces, substituted, and matched.
#include <fontconfig/fontconfig.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string_view>

#include "engine/geometry/text.hpp"

namespace csgeval::geometry {
namespace {

constexpr const char* kDefaultFont = "Liberation Sans:style=Regular";  // FontCache::DEFAULT_FONT

void add_font_dir(FcConfig* config, const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  FcConfigAppFontAddDir(config, reinterpret_cast<const FcChar8*>(dir.c_str()));
}

// Built once per process and never changed afterwards (fontconfig's matching on a built
// configuration is thread-safe), as OpenSCAD's FontCache singleton.
FcConfig* openscad_config() {
  static FcConfig* const config = [] {
    FcConfig* c = FcInitLoadConfig();
    if (!c) return c;
    if (const char* home = std::getenv("HOME")) add_font_dir(c, std::filesystem::path(home) / ".fonts");
    if (const char* paths = std::getenv("OPENSCAD_FONT_PATH")) {
      std::string_view rest(paths);
      while (!rest.empty()) {
        const size_t colon = rest.find(':');
        const std::string_view one = rest.substr(0, colon);
        if (!one.empty()) add_font_dir(c, std::filesystem::absolute(std::filesystem::path(one)));
        rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
      }
    }
    FcConfigBuildFonts(c);
    return c;
  }();
  return config;
}

std::string trimmed(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string get_string(FcPattern* p, const char* object, int n = 0) {
  FcChar8* s = nullptr;
  return FcPatternGetString(p, object, n, &s) == FcResultMatch ? reinterpret_cast<const char*>(s) : "";
}

// True when one of the match's names for `object` equals `wanted` as fontconfig compares names
// (case and blanks ignored, so "LiberationSansNarrow" is "Liberation Sans Narrow").
std::string folded(const char* s) {
  std::string r;
  for (; *s; ++s)
    if (*s != ' ') r += char(std::tolower(static_cast<unsigned char>(*s)));
  return r;
}
bool has_name(FcPattern* match, const char* object, const std::string& wanted) {
  const std::string w = folded(wanted.c_str());
  FcChar8* s = nullptr;
  for (int n = 0; FcPatternGetString(match, object, n, &s) == FcResultMatch; ++n)
    if (folded(reinterpret_cast<const char*>(s)) == w) return true;
  return false;
}

struct PatternDeleter {
  void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using Pattern = std::unique_ptr<FcPattern, PatternDeleter>;

}  // namespace

FontMatch match_font(const std::string& font) {
  FontMatch m;
  const std::string t = trimmed(font);
  m.requested = t.empty() ? kDefaultFont : t;
  FcConfig* config = openscad_config();
  if (!config) return m;
  Pattern pattern(FcNameParse(reinterpret_cast<const FcChar8*>(m.requested.c_str())));
  if (!pattern) return m;
  const std::string family = get_string(pattern.get(), FC_FAMILY), style = get_string(pattern.get(), FC_STYLE);
  FcPatternAddBool(pattern.get(), FC_OUTLINE, FcTrue);
  FcPatternAddBool(pattern.get(), FC_SCALABLE, FcTrue);
  FcConfigSubstitute(config, pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result;
  Pattern match(FcFontMatch(config, pattern.get(), &result));
  if (!match) return m;
  FcChar8* file = nullptr;
  int index = 0;
  if (FcPatternGetString(match.get(), FC_FILE, 0, &file) != FcResultMatch) return m;
  if (FcPatternGetInteger(match.get(), FC_INDEX, 0, &index) != FcResultMatch) return m;
  m.found = true;
  m.file = reinterpret_cast<const char*>(file);
  m.index = index;
  m.family = get_string(match.get(), FC_FAMILY);
  m.style = get_string(match.get(), FC_STYLE);
  m.substituted = (!family.empty() && !has_name(match.get(), FC_FAMILY, family)) ||
                  (!style.empty() && !has_name(match.get(), FC_STYLE, style));
  return m;
}

}  // namespace csgeval::geometry
