#include "tools/cli/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>

namespace csgeval::tools {

namespace {

enum class Kind { kFlag, kValue, kImplicitValue };  // as boost::program_options' value kinds

struct Spec {
  std::string_view name;  // the long name; a one-letter name is also the short option
  Kind kind;
  bool openscad;  // one of OpenSCAD 2021.01's options (openscad.cc), handed on to openscad
};

// OpenSCAD 2021.01's options (openscad.cc's `desc` and `hidden`), then csgeval's own.
constexpr Spec kSpecs[] = {
    {"export-format", Kind::kValue, true}, {"o", Kind::kValue, true},
    {"D", Kind::kValue, true},             {"p", Kind::kValue, true},
    {"P", Kind::kValue, true},             {"h", Kind::kFlag, true},
    {"help", Kind::kFlag, true},           {"v", Kind::kFlag, true},
    {"version", Kind::kFlag, true},        {"info", Kind::kFlag, true},
    {"camera", Kind::kValue, true},        {"autocenter", Kind::kFlag, true},
    {"viewall", Kind::kFlag, true},        {"imgsize", Kind::kValue, true},
    {"render", Kind::kImplicitValue, true}, {"preview", Kind::kImplicitValue, true},
    {"animate", Kind::kValue, true},       {"view", Kind::kValue, true},
    {"projection", Kind::kValue, true},    {"csglimit", Kind::kValue, true},
    {"colorscheme", Kind::kValue, true},   {"d", Kind::kValue, true},
    {"m", Kind::kValue, true},             {"q", Kind::kFlag, true},
    {"quiet", Kind::kFlag, true},          {"hardwarnings", Kind::kFlag, true},
    {"check-parameters", Kind::kValue, true}, {"check-parameter-ranges", Kind::kValue, true},
    {"debug", Kind::kValue, true},         {"s", Kind::kValue, true},
    {"x", Kind::kValue, true},             {"enable", Kind::kValue, true},
    {"openscad", Kind::kValue, false},     {"strict", Kind::kFlag, false},
    {"binary", Kind::kFlag, false},        {"colors", Kind::kFlag, false},
    {"no-snap", Kind::kFlag, false},       {"stats", Kind::kFlag, false},
    {"threads", Kind::kValue, false},      {"dump-ast", Kind::kFlag, false},
    {"output", Kind::kValue, false},       {"frontend", Kind::kValue, false},
    {"export-csg", Kind::kValue, false},   {"csg-digits", Kind::kValue, false},
    {"max-memory", Kind::kValue, false},
};

const Spec* find_spec(std::string_view name, bool allow_prefix) {
  for (const Spec& s : kSpecs)
    if (s.name == name) return &s;
  if (!allow_prefix) return nullptr;
  // boost's allow_guessing: an unambiguous prefix of a long name.
  const Spec* found = nullptr;
  for (const Spec& s : kSpecs) {
    if (s.name.size() > 1 && s.name.starts_with(name)) {
      if (found) throw UsageError{"option '--" + std::string(name) + "' is ambiguous"};
      found = &s;
    }
  }
  return found;
}

struct Parsed {
  const Spec* spec;
  std::optional<std::string> value;
};

// One option from args[i] (advancing i past a separate value): `--name`, `--name=V`,
// `--name V`, `-X`, `-XV`, `-X V`.
Parsed parse_option(const std::vector<std::string_view>& args, std::size_t& i) {
  const std::string_view a = args[i];
  const bool is_long = a.starts_with("--");
  std::string_view name = is_long ? a.substr(2) : a.substr(1, 1);
  std::optional<std::string> value;
  if (is_long) {
    if (std::size_t eq = name.find('='); eq != std::string_view::npos) {
      value = std::string(name.substr(eq + 1));
      name = name.substr(0, eq);
    }
  } else if (a.size() > 2) {
    value = std::string(a.substr(2));
  }
  const Spec* spec = find_spec(name, is_long);
  if (!spec) throw UsageError{"unknown option '" + std::string(a) + "'"};
  if (spec->kind == Kind::kFlag && value)
    throw UsageError{"option '" + std::string(a) + "' takes no value"};
  if (spec->kind == Kind::kValue && !value) {
    if (i + 1 == args.size()) throw UsageError{"option '" + std::string(a) + "' needs a value"};
    value = std::string(args[++i]);
  }
  // boost 1.74 gives an implicit-value option (--render, --preview) the next word unless that is
  // an option: `openscad --render model.scad` has no input file. So does csgeval.
  if (spec->kind == Kind::kImplicitValue && !value)
    value = i + 1 < args.size() && !args[i + 1].starts_with("-") ? std::string(args[++i]) : std::string();
  return {spec, value};
}

int positive_number(const std::string& n, const char* option) {
  int v = 0;
  const auto r = std::from_chars(n.data(), n.data() + n.size(), v);
  if (r.ec != std::errc() || r.ptr != n.data() + n.size() || v < 1)
    throw UsageError{std::string(option) + " needs a positive number, not '" + n + "'"};
  return v;
}

// A size in bytes: a number with an optional binary unit, K, M, G or T (KiB, MB, ... alike).
double memory_size(const std::string& text, const char* option) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  std::string unit(r.ptr, text.data() + text.size());
  std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::toupper(c); });
  if (unit.ends_with("IB")) unit.resize(unit.size() - 2);
  else if (unit.size() == 2 && unit.back() == 'B') unit.resize(1);
  constexpr std::string_view kUnits = "KMGT";
  const size_t power = unit.empty() ? 0 : unit.size() == 1 ? kUnits.find(unit[0]) + 1 : 0;
  if (r.ec != std::errc() || !(v > 0) || (!unit.empty() && power == 0) || power > kUnits.size())
    throw UsageError{std::string(option) + " needs a size such as 8G, 512M or 1.5GiB, not '" + text + "'"};
  for (size_t p = 0; p < power; ++p) v *= 1024;
  return v;
}

// OpenSCAD's flagConvert for --check-parameters and --check-parameter-ranges.
void check_flag_value(const std::string& name, const std::string& value) {
  if (value != "true" && value != "false")
    throw UsageError{"could not parse '--" + name + " " + value + "' as flag (true or false)"};
}

// OpenSCAD prints its help and fails when -p, -P, -d or -m is given twice.
void set_once(std::string& field, const std::string& value, std::string_view option) {
  if (!field.empty()) throw UsageError{"option -" + std::string(option) + " given more than once"};
  if (value.empty()) throw UsageError{"option -" + std::string(option) + " needs a value"};
  field = value;
}

void take(CommandLine& cl, const Spec& spec, const std::optional<std::string>& value) {
  const std::string_view n = spec.name;
  const std::string v = value.value_or("");
  if (n == "h" || n == "help") cl.help = true;
  else if (n == "v" || n == "version") cl.version = true;
  else if (n == "info") cl.info = true;
  else if (n == "q" || n == "quiet") cl.quiet = true;
  else if (n == "hardwarnings") cl.hardwarnings = true;
  else if (n == "strict") cl.strict = true;
  else if (n == "dump-ast") cl.dump_ast = true;
  else if (n == "stats") cl.stats = true;
  else if (n == "binary") cl.binary = true;
  else if (n == "colors") cl.colors = true;
  else if (n == "no-snap") cl.no_snap = true;
  else if (n == "threads") cl.threads = positive_number(v, "--threads");
  else if (n == "max-memory") cl.max_memory = memory_size(v, "--max-memory");
  else if (n == "openscad") cl.openscad = v;
  else if (n == "o" || n == "output" || n == "s" || n == "x") {
    if (v.empty()) throw UsageError{"empty output file name"};
    if (n == "s" || n == "x")  // openscad.cc's words
      cl.notices.push_back("DEPRECATED: The -" + std::string(n) + " option is deprecated. Use -o instead.");
    cl.outputs.push_back({v, std::nullopt, ""});
  } else if (n == "export-format") cl.export_format = v;
  else if (n == "D") cl.defines.push_back(v);
  else if (n == "p") set_once(cl.parameter_file, v, n);
  else if (n == "P") set_once(cl.parameter_set, v, n);
  else if (n == "d") set_once(cl.deps_file.emplace(cl.deps_file.value_or("")), v, n);
  else if (n == "m") set_once(cl.make_command.emplace(cl.make_command.value_or("")), v, n);
  else if (n == "check-parameters" || n == "check-parameter-ranges") {
    check_flag_value(std::string(n), v);
    if (n == "check-parameter-ranges") cl.check_parameter_ranges = v == "true";
    else cl.check_parameters = v == "true";
  } else if (n == "frontend") {
    if (v != "native" && v != "openscad") throw UsageError{"--frontend is native or openscad, not '" + v + "'"};
    cl.native_frontend = v == "native";
  } else if (n == "export-csg") {
    if (v.empty()) throw UsageError{"empty --export-csg file name"};
    cl.export_csg = v;
  } else if (n == "csg-digits") {
    if (v != "0" && v != "6") throw UsageError{"--csg-digits is 0 or 6, not '" + v + "'"};
    cl.csg_digits = v == "6" ? 6 : 0;
  }
  else if (n == "animate") cl.animate = positive_number(v, "--animate") > 0;
}

// An output's format: --export-format for every output, else the extension (OpenSCAD's rule).
void resolve_format(Output& out, const CommandLine& cl) {
  std::string name = cl.export_format.value_or("");
  if (name.empty()) {
    const std::size_t slash = out.file.find_last_of('/'), dot = out.file.find_last_of('.');
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) name = out.file.substr(dot + 1);
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  }
  constexpr std::string_view kOpenscadOnly[] = {"png", "echo", "csg", "ast", "term", "pdf", "nef3", "nefdbg", "param"};
  if (std::find(std::begin(kOpenscadOnly), std::end(kOpenscadOnly), name) != std::end(kOpenscadOnly)) {
    out.openscad_format = name;
    return;
  }
  out.format = io::format_from_name(name);
  if (!out.format) {
    if (cl.export_format) throw UsageError{"unknown export format '" + name + "'"};
    if (out.file == "-") throw UsageError{"writing to stdout needs --export-format"};
    throw UsageError{"cannot tell the format of '" + out.file + "': use a known extension or --export-format"};
  }
  out.openscad_format = name;
  if (cl.binary) {
    if (*out.format != io::Format::kAsciiStl && *out.format != io::Format::kBinaryStl)
      throw UsageError{"--binary applies to STL output only"};
    out.format = io::Format::kBinaryStl;
  }
  if (cl.colors && *out.format != io::Format::kOff && *out.format != io::Format::kAmf)
    throw UsageError{"--colors applies to OFF and AMF output only"};
}

void check_outputs(CommandLine& cl) {
  int to_stdout = 0;
  for (Output& out : cl.outputs) {
    resolve_format(out, cl);
    to_stdout += out.file == "-";
  }
  to_stdout += cl.export_csg == "-";
  if (to_stdout > 1) throw UsageError{"more than one output to stdout"};
  if (to_stdout && cl.dump_ast) throw UsageError{"--dump-ast and -o - both write to stdout"};
  if (cl.deps_file && cl.outputs.empty() && !cl.export_csg) throw UsageError{"-d needs an output file (-o FILE) to name"};
}

}  // namespace

CommandLine parse_command_line(const std::vector<std::string_view>& args) {
  CommandLine cl;
  bool only_files = false;
  std::vector<std::string> inputs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (only_files || a.size() < 2 || a[0] != '-') {
      inputs.emplace_back(a);
      continue;
    }
    if (a == "--") {
      only_files = true;
      continue;
    }
    const Parsed p = parse_option(args, i);
    take(cl, *p.spec, p.value);
    const std::string_view n = p.spec->name;
    if (p.spec->openscad && n != "o" && n != "s" && n != "x") cl.openscad_options.push_back({std::string(n), p.value});
  }
  if (cl.openscad.empty())
    if (const char* env = std::getenv("OPENSCAD"); env && *env) cl.openscad = env;
  if (cl.help || cl.version || cl.info) return cl;
  if (inputs.empty()) throw UsageError{"no input file"};
  if (inputs.size() > 1) throw UsageError{"more than one input file ('" + inputs[1] + "')"};
  cl.input = inputs[0];
  if (cl.outputs.empty() && !cl.dump_ast && !cl.stats && !cl.export_csg)
    throw UsageError{"no output file (-o FILE)"};
  check_outputs(cl);
  return cl;
}

std::vector<std::string> openscad_arguments(const CommandLine& cl, const std::vector<std::string_view>& except) {
  std::vector<std::string> args;
  for (const CommandLine::OpenscadOption& o : cl.openscad_options) {
    if (std::find(except.begin(), except.end(), o.name) != except.end()) continue;
    if (o.name.size() == 1) {
      args.push_back("-" + o.name);
      if (o.value) args.push_back(*o.value);
    } else {
      args.push_back("--" + o.name + (o.value ? "=" + *o.value : ""));
    }
  }
  return args;
}

}  // namespace csgeval::tools
