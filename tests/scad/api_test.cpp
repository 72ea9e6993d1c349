// scad::evaluate_file, evaluate_text and write_csg: full-precision numbers, locations in included
// files, errors with file:line:col, the files a model read, and the number formats.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "parser/ast_compare.hpp"
#include "base/diagnostics.hpp"
#include "parser/parse.hpp"
#include "scad/number_format.hpp"
#include "tests/scad/scad_support.hpp"

namespace csgeval::scad::testing {
namespace {

namespace fs = std::filesystem;

struct Folder {
  Folder() {
    std::string pattern = (fs::temp_directory_path() / "csgeval-scad-api-XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~Folder() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    fs::create_directories((path / name).parent_path());
    std::ofstream(path / name, std::ios::binary) << text;
    return path / name;
  }
  fs::path path;
};

const parser::Node& only_child(const parser::Node& n) {
  EXPECT_EQ(n.children.size(), 1u);
  return n.children.at(0);
}

TEST(ScadApi, NumbersKeepFullPrecision) {
  Folder f;
  const Result r = evaluate_file(f.write("t.scad", "translate([1/3, 0, 0]) rotate(120) cube(1);").string());
  ASSERT_EQ(r.ast.roots.size(), 1u);
  const auto& m = r.ast.roots[0].arguments.at(0).value.vector();
  EXPECT_EQ(m[0].vector()[3].number(), 1.0 / 3.0);
  const auto& rot = only_child(r.ast.roots[0]).arguments.at(0).value.vector();
  EXPECT_EQ(rot[0].vector()[0].number(), -0.5);  // cos(120) is exact in OpenSCAD's degree trig
  EXPECT_EQ(rot[0].vector()[1].number(), -0.86602540378443859659);
  // Full precision reads back to the same tree; 6 digits is OpenSCAD's text.
  const parser::Ast again = parser::parse(write_csg(r.ast, 0), "t.csg");
  EXPECT_TRUE(parser::equal_ignoring_locations(again, r.ast));
  EXPECT_NE(write_csg(r.ast, 6).find("[[1, 0, 0, 0.333333]"), std::string::npos);
}

TEST(ScadApi, LocationsPointIntoIncludedFiles) {
  Folder f;
  f.write("lib/part.scad", "module part() {\n  sphere(2);\n}\n");
  const Result r = evaluate_file(f.write("t.scad", "include <lib/part.scad>\ncube(1);\npart();\n").string());
  ASSERT_EQ(r.ast.roots.size(), 2u);
  EXPECT_EQ(r.ast.roots[0].location.line, 2u);
  EXPECT_EQ(r.ast.file_of(r.ast.roots[0].location), r.ast.file);
  const parser::Node& sphere = only_child(r.ast.roots[1]);
  EXPECT_EQ(sphere.name, "sphere");
  EXPECT_EQ(sphere.location.line, 2u);
  EXPECT_EQ(sphere.location.column, 3u);
  EXPECT_EQ(r.ast.file_of(sphere.location), "lib/part.scad");
}

TEST(ScadApi, SyntaxErrorsSayFileLineAndColumn) {
  Folder f;
  const fs::path file = f.write("t.scad", "a = 1;\nb = [1 2];\n");
  std::vector<std::string> lines;
  Options o;
  o.on_message = [&](const std::string& line) { lines.push_back(line); };
  try {
    evaluate_file(file.string(), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 8u);
    EXPECT_EQ(e.message(), "Parser error: syntax error");
    EXPECT_NE(std::string(e.what()).find("t.scad:2:8: Parser error: syntax error"), std::string::npos);
  }
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0].rfind("ERROR: Parser error: syntax error in file ", 0), 0u);
  EXPECT_NE(lines[0].find("line 2"), std::string::npos);
}

TEST(ScadApi, MissingFileIsAnError) {
  EXPECT_THROW(evaluate_file("/nonexistent/folder/model.scad"), Error);
}

TEST(ScadApi, ResultMessagesAreTheShownLines) {
  Folder f;
  const Result r = evaluate_file(f.write("t.scad", "echo(1); x = nope; echo(\"s\", [1, \"a\"]);").string());
  ASSERT_EQ(r.messages.size(), 3u);
  // The file's assignments come before its instantiations, as in OpenSCAD.
  EXPECT_EQ(r.messages[0], "WARNING: Ignoring unknown variable 'nope' in file t.scad, line 1");
  EXPECT_EQ(r.messages[1], "ECHO: 1");
  EXPECT_EQ(r.messages[2], "ECHO: \"s\", [1, \"a\"]");
}

TEST(ScadApi, PreviewIsAnOption) {
  Folder f;
  const fs::path file = f.write("t.scad", "echo($preview);");
  EXPECT_EQ(evaluate_file(file.string()).messages.at(0), "ECHO: false");
  Options o;
  o.preview = true;
  EXPECT_EQ(evaluate_file(file.string(), o).messages.at(0), "ECHO: true");
}

TEST(ScadApi, EvaluationErrorsLeaveAnEmptyTree) {
  Folder f;
  const Result r = evaluate_file(f.write("t.scad", "cube(1);\nassert(false, \"stop\");\nsphere(1);\n").string());
  EXPECT_TRUE(r.ast.roots.empty());
  EXPECT_EQ(r.messages.at(0), "ERROR: Assertion 'false' failed: \"stop\" in file t.scad, line 2");
}

// handle_dep: each file once, in the order the model reads them, the main file as named; a
// missing import is still a dependency (make may be asked to build it), a missing use<> is not.
TEST(ScadApi, DependenciesAreTheFilesTheModelRead) {
  Folder f;
  f.write("inc.scad", "include <inc2.scad>\n");
  f.write("inc2.scad", "a = 1;\n");
  const fs::path main = f.write("t.scad", "include <inc.scad>\ninclude <inc.scad>\nuse <missing.scad>\n"
                                          "import(\"p.stl\");\nimport(\"p.stl\");\n");
  std::vector<std::string> told;
  Options o;
  o.on_dependency = [&told](const std::string& file) { told.push_back(file); };
  const Result r = evaluate_file(main.string(), o);
  const std::string folder = f.path.string();
  EXPECT_EQ(r.dependencies, (std::vector<std::string>{main.string(), folder + "/inc.scad", folder + "/inc2.scad",
                                                      folder + "/p.stl"}));
  EXPECT_EQ(told, r.dependencies);
}

// A model that is no file (stdin): named as given, in the current folder, no dependency itself.
TEST(ScadApi, TextIsEvaluatedUnderItsName) {
  const Result r = evaluate_text("<stdin>", "x = nope; cube(1);");
  EXPECT_EQ(r.messages.at(0), "WARNING: Ignoring unknown variable 'nope' in file <stdin>, line 1");
  EXPECT_TRUE(r.dependencies.empty());
  ASSERT_EQ(r.ast.roots.size(), 1u);
  EXPECT_EQ(r.ast.roots[0].name, "cube");
}

// value.cc's format (double-conversion, 6 digits, ties up) and ostream's (%g, ties to even).
TEST(ScadNumberFormat, ValueText) {
  EXPECT_EQ(format_number(1234565), "1.23457e+6");
  EXPECT_EQ(format_number(123456.5), "123457");
  EXPECT_EQ(format_number(12345.25), "12345.3");
  EXPECT_EQ(format_number(0.00001234), "0.00001234");
  EXPECT_EQ(format_number(0.000001234), "1.234e-6");
  EXPECT_EQ(format_number(999999.5), "1e+6");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1e21), "1e+21");
  EXPECT_EQ(format_number(-1.0 / 0.0), "-inf");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
}

TEST(ScadNumberFormat, StreamText) {
  EXPECT_EQ(format_stream_number(1234565), "1.23456e+06");
  EXPECT_EQ(format_stream_number(0.00001234), "1.234e-05");
  EXPECT_EQ(format_stream_number(-0.0), "-0");
  EXPECT_EQ(format_stream_number(100000), "100000");
  EXPECT_EQ(format_fixed(0.01), "0.010000");
}

}  // namespace
}  // namespace csgeval::scad::testing
