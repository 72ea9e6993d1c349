#include "tests/e2e/support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/io/read_mesh.hpp"
#include "parser/parse.hpp"

namespace csgeval::e2e {

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "csgeval-e2e-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path_, ec);
}

fs::path TempDir::file(const std::string& name, const std::string& contents) const {
  const fs::path p = path_ / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << contents;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome run_command(const std::string& command, const fs::path& dir) {
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  const std::string line = "cd '" + dir.string() + "' && " + command + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(line.c_str());
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool Evaluated::warned(const std::string& needle) const {
  for (const std::string& m : warnings.messages())
    if (m.find(needle) != std::string::npos) return true;
  return false;
}

Evaluated evaluate_text(const std::string& csg, const compile::ModelOptions& options, const fs::path& folder) {
  Evaluated e;
  const parser::Ast ast = parser::parse(csg, "t.csg");
  e.model = compile::evaluate_model(ast, folder, e.warnings, options, &e.stats);
  return e;
}

bool have_openscad() { return std::system("command -v openscad >/dev/null 2>&1") == 0; }

TriangleMesh openscad_result(const std::string& csg, const fs::path& dir, std::string* log) {
  const fs::path in = dir / "openscad_case.csg", out = dir / "openscad_case.stl";
  std::ofstream(in) << "intersection() {\n cube(size = [1e7, 1e7, 1e7], center = true);\n group() {\n" << csg
                    << "\n }\n}\n";
  fs::remove(out);
  const Outcome r = run_command("openscad --export-format binstl -o '" + out.string() + "' '" + in.string() + "'", dir);
  if (log) *log = r.out + r.err;
  if (r.exit_code != 0 || !fs::exists(out)) return {};
  return io::read_mesh(out);
}

}  // namespace csgeval::e2e
