#include "tests/scad/scad_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "base/diagnostics.hpp"

namespace csgeval::scad::testing {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

struct InFolder {
  explicit InFolder(const fs::path& folder) : saved(fs::current_path()) { fs::current_path(folder); }
  ~InFolder() { fs::current_path(saved); }
  fs::path saved;
};

fs::path fresh_folder() {
  std::string pattern = (fs::temp_directory_path() / "csgeval-scad-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

}  // namespace

ScadRun run_native(const fs::path& file, Options options) {
  InFolder in(file.parent_path().empty() ? fs::path(".") : file.parent_path());
  options.preview = true;
  ScadRun run;
  options.on_message = [&run](const std::string& line) { run.messages += line + "\n"; };
  try {
    run.csg = write_csg(evaluate_file(file.filename().string(), options).ast, 6);
  } catch (const Error&) {
    run.parsed = false;
  }
  return run;
}

ScadRun run_text(const std::string& text, Options options, const std::vector<std::pair<std::string, std::string>>& extra) {
  const fs::path folder = fresh_folder();
  std::ofstream(folder / "t.scad", std::ios::binary) << text;
  for (const auto& [name, content] : extra) {
    fs::create_directories((folder / name).parent_path());
    std::ofstream(folder / name, std::ios::binary) << content;
  }
  ScadRun run = run_native(folder / "t.scad", std::move(options));
  fs::remove_all(folder);
  return run;
}

bool have_openscad() { return std::system("command -v openscad > /dev/null 2>&1") == 0; }

std::optional<ScadRun> run_openscad(const fs::path& file, const std::vector<std::string>& arguments) {
  if (!have_openscad()) return std::nullopt;
  const fs::path out = fresh_folder();
  std::string command = "cd '" + fs::absolute(file).parent_path().string() + "' && openscad -o '" +
                        (out / "x.csg").string() + "'";
  for (const std::string& a : arguments) command += " '" + a + "'";
  command += " '" + file.filename().string() + "' > '" + (out / "log").string() + "' 2>&1";
  const int status = std::system(command.c_str());
  ScadRun run;
  run.messages = read_text(out / "log");
  run.parsed = fs::exists(out / "x.csg");
  if (run.parsed) run.csg = read_text(out / "x.csg");
  (void)status;
  fs::remove_all(out);
  return run;
}

}  // namespace csgeval::scad::testing
