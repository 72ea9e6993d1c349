// Bad input: each error names the place and what was expected there, exactly.
#include <random>
#include <regex>

#include "tests/parser/test_support.hpp"

namespace csgeval::parser::testing {
namespace {

TEST(Errors, ErrorCarriesFileLocationAndMessage) {
  try {
    parse("cube(1);\n  @", "dir/model.csg");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "dir/model.csg:2:3: expected a statement, found '@'");
    EXPECT_EQ(e.file(), "dir/model.csg");
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 3u);
    EXPECT_EQ(e.message(), "expected a statement, found '@'");
  }
}

TEST(Errors, UnterminatedString) {
  EXPECT_EQ(parse_error("cube(size = \"abc"),
            "t.csg:1:17: expected '\"' to close the string opened at 1:13, found end of file");
  EXPECT_EQ(parse_error("text(\"a\\\"\n"),
            "t.csg:2:1: expected '\"' to close the string opened at 1:6, found end of file");
}

TEST(Errors, UnterminatedBlock) {
  EXPECT_EQ(parse_error("group() {\n\tcube(1);\n"),
            "t.csg:3:1: expected '}' to close the block of 'group' opened at 1:9, found end of file");
  EXPECT_EQ(parse_error("a() { { b(); }"),
            "t.csg:1:15: expected '}' to close the block of 'a' opened at 1:5, found end of file");
  EXPECT_EQ(parse_error("{ a();"), "t.csg:1:7: expected '}' to close the block opened at 1:1, found end of file");
}

TEST(Errors, UnterminatedVector) {
  EXPECT_EQ(parse_error("cube([1, 2"),
            "t.csg:1:11: expected ',' or ']' to close the vector opened at 1:6, found end of file");
  EXPECT_EQ(parse_error("m([[1, 2], [3"),
            "t.csg:1:14: expected ',' or ']' to close the vector opened at 1:12, found end of file");
  EXPECT_EQ(parse_error("cube([1, 2);"),
            "t.csg:1:11: expected ',' or ']' to close the vector opened at 1:6, found ')'");
  EXPECT_EQ(parse_error("f([0 : 1"),
            "t.csg:1:9: expected ':' or ']' to close the vector opened at 1:3, found end of file");
  EXPECT_EQ(parse_error("f([0 : 1 : 2 : 3])"),
            "t.csg:1:14: expected ']' to close the vector opened at 1:3, found ':'");
  EXPECT_EQ(parse_error("f([,1])"), "t.csg:1:5: expected ']' to close the vector opened at 1:3, found '1'");
}

TEST(Errors, UnterminatedComment) {
  EXPECT_EQ(parse_error("cube(1); /* x\n"),
            "t.csg:2:1: expected '*/' to close the comment opened at 1:10, found end of file");
  EXPECT_EQ(parse_error("cube(1 /* x */ /*/"),
            "t.csg:1:19: expected '*/' to close the comment opened at 1:16, found end of file");
}

TEST(Errors, UnterminatedCall) {
  EXPECT_EQ(parse_error("cube"), "t.csg:1:5: expected '(', found end of file");
  EXPECT_EQ(parse_error("cube("), "t.csg:1:6: expected an argument or ')', found end of file");
  EXPECT_EQ(parse_error("cube(1"), "t.csg:1:7: expected ',' or ')', found end of file");
  EXPECT_EQ(parse_error("cube(1)"), "t.csg:1:8: expected ';', '{' or a module call, found end of file");
  EXPECT_EQ(parse_error("cube(size ="), "t.csg:1:12: expected a value, found end of file");
}

TEST(Errors, StrayCharacters) {
  EXPECT_EQ(parse_error("cube(1); @"), "t.csg:1:10: expected a statement, found '@'");
  EXPECT_EQ(parse_error("}"), "t.csg:1:1: expected a statement, found '}'");
  EXPECT_EQ(parse_error("group() { cube(); ] }"), "t.csg:1:19: expected a statement or '}', found ']'");
  EXPECT_EQ(parse_error("cube(1) @"), "t.csg:1:9: expected ';', '{' or a module call, found '@'");
  EXPECT_EQ(parse_error("a() }"), "t.csg:1:5: expected ';', '{' or a module call, found '}'");
  EXPECT_EQ(parse_error("cube(1 @)"), "t.csg:1:8: expected ',' or ')', found '@'");
  EXPECT_EQ(parse_error("cube(1 2)"), "t.csg:1:8: expected ',' or ')', found '2'");
  EXPECT_EQ(parse_error("cube(@)"), "t.csg:1:6: expected an argument or ')', found '@'");
  EXPECT_EQ(parse_error("cube(1,)"), "t.csg:1:8: expected an argument, found ')'");
  EXPECT_EQ(parse_error("cube(size = )"), "t.csg:1:13: expected a value, found ')'");
  EXPECT_EQ(parse_error("cube(-)"), "t.csg:1:7: expected a number after the sign, found ')'");
  EXPECT_EQ(parse_error("cube(- \"a\")"), "t.csg:1:8: expected a number after the sign, found '\"'");
  EXPECT_EQ(parse_error("#;"), "t.csg:1:2: expected a module name, found ';'");
  EXPECT_EQ(parse_error("cube(1e)"), "t.csg:1:7: expected ',' or ')', found 'e'");
  EXPECT_EQ(parse_error("cube(x)"), "t.csg:1:6: expected an argument or ')', found 'x'");
  EXPECT_EQ(parse_error("cube(truex)"), "t.csg:1:6: expected an argument or ')', found 'truex'");
  EXPECT_EQ(parse_error("f([1, @])"), "t.csg:1:7: expected a value or ']', found '@'");
  EXPECT_EQ(parse_error("f([@])"), "t.csg:1:4: expected a value or ']', found '@'");
  EXPECT_EQ(parse_error("f([1 : \"a\"])"), "t.csg:1:8: expected a number, found '\"'");
  EXPECT_EQ(parse_error("f([\"a\" : 1])"), "t.csg:1:4: expected a number (the start of a range), found '\"'");
  EXPECT_EQ(parse_error("f(1 = 2);"), "t.csg:1:5: expected ',' or ')', found '='");
}

TEST(Errors, KeywordsAreNotNames) {
  EXPECT_EQ(parse_error("true();"), "t.csg:1:1: expected a module name, found 'true'");
  EXPECT_EQ(parse_error("module();"), "t.csg:1:1: expected a module name, found 'module'");
  EXPECT_EQ(parse_error("f(for = 1);"), "t.csg:1:3: expected an argument or ')', found 'for'");
  EXPECT_EQ(parse_error("123();"), "t.csg:1:1: expected a module name, found '123'");
}

TEST(Errors, NulBytes) {
  using namespace std::string_literals;
  EXPECT_EQ(parse_error("cube(1);\0"s), "t.csg:1:9: expected text, found a NUL byte (a binary file?)");
  EXPECT_EQ(parse_error("a();\n// x\0y\n"s), "t.csg:2:5: expected text, found a NUL byte (a binary file?)");
  EXPECT_EQ(parse_error("text(\"a\0b\");"s), "t.csg:1:8: expected text, found a NUL byte (a binary file?)");
}

TEST(Errors, NonTextBytes) {
  EXPECT_EQ(parse_error("\x89PNG\r\n\x1A\n"), "t.csg:1:1: expected a statement, found byte 0x89");
  EXPECT_EQ(parse_error("\xEF\xBB\xBF" "cube();"), "t.csg:1:1: expected a statement, found byte 0xEF");
  EXPECT_EQ(parse_error("cube(1)\x01;"), "t.csg:1:8: expected ';', '{' or a module call, found byte 0x01");
}

// Random bytes, and random cuts of valid text: every outcome is an Ast or a located Error.
TEST(Errors, GarbageNeverCrashes) {
  const std::regex located(R"(t\.csg:[0-9]+:[0-9]+: .+)");
  const std::string valid =
      "group() {\n\tmultmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 750], [0, 0, 0, 1]]) {\n"
      "%\t\tcylinder($fn = 0, $fa = 12, $fs = 2, h = 1500, r1 = 150, r2 = 105, center = true);\n"
      "\t\ttext(text = \"a\\\"b\", font = \"\", range = [0 : 2 : 10]);\n\t}\n}\n";
  std::mt19937 random(12345);
  int errors = 0;
  for (int round = 0; round < 2000; ++round) {
    std::string text;
    if (round % 2 == 0) {
      std::size_t n = random() % 64;
      for (std::size_t i = 0; i < n; ++i) text += char(random() % 256);
    } else {
      text = valid.substr(0, random() % valid.size());
      if (!text.empty()) text[random() % text.size()] = "[](){};,:=\"/*#%!-\n x1"[random() % 22];
    }
    try {
      parse(text, "t.csg");
    } catch (const Error& e) {
      ++errors;
      EXPECT_TRUE(std::regex_match(std::string(e.what()), located)) << e.what();
    }
  }
  EXPECT_GT(errors, 1000);
}

}  // namespace
}  // namespace csgeval::parser::testing
