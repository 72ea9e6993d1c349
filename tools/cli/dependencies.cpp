#include "tools/cli/dependencies.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "parser/diagnostics.hpp"
#include "tools/cli/subprocess.hpp"

namespace csgeval::tools {

namespace fs = std::filesystem;

namespace {

// The nodes whose `file` argument names a file OpenSCAD reads (import.cc, surface.cc,
// linearextrude.cc, rotateextrude.cc call handle_dep for it).
bool reads_a_file(const std::string& node) {
  return node == "import" || node == "surface" || node == "linear_extrude" || node == "rotate_extrude";
}

void collect(const parser::Node& node, const fs::path& folder, std::vector<std::string>& files,
             std::set<std::string>& seen) {
  if (reads_a_file(node.name))
    if (const parser::Argument* a = node.find("file"); a && a->value.is_string() && !a->value.string().empty()) {
      const fs::path name(a->value.string());
      const std::string file = name.is_absolute() ? name.string() : (folder / name).string();
      if (seen.insert(file).second) files.push_back(file);
    }
  for (const parser::Node& c : node.children) collect(c, folder, files, seen);
}

std::string escaped(const std::string& file) {
  std::string out;
  for (char c : file) {
    if (c == ' ') out += '\\';
    out += c;
  }
  return out;
}

// OpenSCAD's shell quoting of the file name for -m: '...' with ' as '\''.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::vector<std::string> read_dependency_list(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::vector<std::string> files;
  std::string word;
  bool target_done = false;
  auto flush = [&] {
    if (!word.empty() && target_done) files.push_back(word);
    word.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == ' ') {
      word += ' ';
      ++i;
    } else if (c == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
      flush();
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      flush();
    } else if (c == ':' && !target_done && (i + 1 == text.size() || text[i + 1] == ' ' || text[i + 1] == '\n')) {
      word.clear();
      target_done = true;
    } else {
      word += c;
    }
  }
  flush();
  return files;
}

std::vector<std::string> files_read_by(const parser::Ast& ast, const fs::path& folder) {
  std::vector<std::string> files;
  std::set<std::string> seen;
  // OpenSCAD's document path: the model's absolute folder, without a trailing "/.".
  const fs::path absolute = fs::absolute(folder).lexically_normal();
  for (const parser::Node& n : ast.roots) collect(n, absolute, files, seen);
  return files;
}

void write_dependency_file(const std::string& path, const std::string& target, const std::vector<std::string>& files) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << target << ":";
  for (const std::string& f : files) out << " \\\n\t" << escaped(f);
  out << "\n";
  out.close();
  if (!out) throw Error("cannot write the dependency file '" + path + "'");
}

void make_missing(const std::string& make_command, const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    if (fs::exists(f)) continue;
    Subprocess p;
    p.argv = {"/bin/sh", "-c", make_command + " " + shell_quoted(f)};
    (void)run(p);  // as OpenSCAD: its status is not checked; a file still missing is warned about later
  }
}

}  // namespace csgeval::tools
