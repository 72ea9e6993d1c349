// Interned names: every identifier of a program becomes a small integer, so that variable, function
// and module lookups compare integers. One table per evaluation session (no global state).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace csgeval::scad {

using Symbol = uint32_t;
inline constexpr Symbol kNoSymbol = 0;

class Symbols {
 public:
  Symbols() { names_.emplace_back(); }

  Symbol intern(std::string_view name) {
    auto it = ids_.find(std::string(name));
    if (it != ids_.end()) return it->second;
    const Symbol id = Symbol(names_.size());
    names_.emplace_back(name);
    // OpenSCAD's config variables: a '$' name except $children (context.cc: is_config_variable).
    dynamic_.push_back(!name.empty() && name[0] == '$' && name != "$children");
    ids_.emplace(std::string(name), id);
    return id;
  }
  // The id of `name`, or kNoSymbol when no one interned it.
  Symbol find(std::string_view name) const {
    auto it = ids_.find(std::string(name));
    return it == ids_.end() ? kNoSymbol : it->second;
  }
  const std::string& name(Symbol s) const { return names_[s]; }
  // Dynamically scoped ($fn, ... but not $children).
  bool is_dynamic(Symbol s) const { return s != kNoSymbol && dynamic_[s - 1]; }

 private:
  std::vector<std::string> names_;
  std::vector<bool> dynamic_;
  std::unordered_map<std::string, Symbol> ids_;
};

}  // namespace csgeval::scad
