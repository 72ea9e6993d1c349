// Bad input for the .scad parser: every feature program mutated many ways (bytes changed,
// inserted, removed, the text cut short, nested deep) parses or stops with its error, never
// crashes or hangs.
#include <gtest/gtest.h>
#include <pthread.h>

#include <filesystem>
#include <random>
#include <string>

#include "scad/parser.hpp"
#include "scad/session.hpp"
#include "tests/scad/scad_support.hpp"

namespace csgeval::scad::testing {
namespace {

namespace fs = std::filesystem;

// Parses `text` as the file t.scad; true when it parsed. On a large stack, as evaluate_file
// parses (the parser recurses once per nesting level, up to OpenSCAD's depth).
bool parses(const std::string& text) {
  struct Job {
    const std::string* text;
    bool parsed = false;
  } job{&text};
  auto body = [](void* p) -> void* {
    Job* j = static_cast<Job*>(p);
    Options options;
    Session session(options);
    session.main_path = (fs::temp_directory_path() / "t.scad").string();
    session.main_folder = fs::temp_directory_path().string();
    j->parsed = parse_program(session, session.main_path, *j->text + "\n\x03\n", session.main_path) != nullptr;
    return nullptr;
  };
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, std::size_t(1) << 30);
  pthread_t thread;
  EXPECT_EQ(pthread_create(&thread, &attr, body, &job), 0);
  pthread_attr_destroy(&attr);
  pthread_join(thread, nullptr);
  return job.parsed;
}

std::string mutate(std::string text, std::mt19937& rng) {
  static const std::string kPieces[] = {"(", ")", "[", "]", "{", "}", ";", ",", "=", "for", "let", "each", "if",
                                        "else", "function", "module", "\"", "/*", "//", "\\", "$", "1e", ".",
                                        "include <", "use <", ">", "!", "#", "%", "*", "?", ":", "\xc2\xa0", "\x03"};
  const int changes = 1 + int(rng() % 4);
  for (int k = 0; k < changes && !text.empty(); ++k) {
    const std::size_t at = rng() % text.size();
    switch (rng() % 4) {
      case 0: text[at] = char(rng() % 256); break;
      case 1: text.insert(at, kPieces[rng() % std::size(kPieces)]); break;
      case 2: text.erase(at, 1 + rng() % 8); break;
      default: text.resize(at); break;
    }
  }
  return text;
}

TEST(ScadParserRobustness, MutatedProgramsParseOrFailCleanly) {
  std::mt19937 rng(20210131);
  int parsed = 0, failed = 0;
  for (const auto& e : fs::directory_iterator(fs::path(CSGEVAL_SOURCE_DIR) / "tests" / "scad" / "features")) {
    if (e.path().extension() != ".scad") continue;
    const std::string text = read_text(e.path());
    if (text.size() > 20000) continue;
    for (int i = 0; i < 150; ++i) (parses(mutate(text, rng)) ? parsed : failed)++;
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(failed, 0);
}

TEST(ScadParserRobustness, DeepNestingStopsWithAnError) {
  for (const char* open : {"(", "[", "-", "!", "[for(i=1)", "let(a=1)", "function(x)"}) {
    std::string text = "x = ";
    for (int i = 0; i < 30000; ++i) text += open;
    text += "1;";
    EXPECT_FALSE(parses(text)) << open;
  }
  std::string modules;
  for (int i = 0; i < 30000; ++i) modules += "translate([1, 0, 0]) ";
  EXPECT_FALSE(parses(modules + "cube(1);"));
  std::string blocks(30000, '{');
  EXPECT_FALSE(parses(blocks));
}

}  // namespace
}  // namespace csgeval::scad::testing
