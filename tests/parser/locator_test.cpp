#include <gtest/gtest.h>

#include <random>
#include <string>

#include "parser/locator.hpp"

namespace csgeval::parser {
namespace {

SourceLocation brute_force(const std::string& text, std::size_t offset) {
  SourceLocation where{1, 1};
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

TEST(Locator, LinesCountNewlinesAndColumnsCountBytes) {
  std::string text = "ab\n\tc\r\n\xC3\xA9x\n";
  Locator locator(text.data());
  EXPECT_EQ(locator.locate(text.data()), (SourceLocation{1, 1}));
  EXPECT_EQ(locator.locate(text.data() + 2), (SourceLocation{1, 3}));
  EXPECT_EQ(locator.locate(text.data() + 4), (SourceLocation{2, 2}));
  EXPECT_EQ(locator.locate(text.data() + 9), (SourceLocation{3, 3}));
  EXPECT_EQ(locator.locate(text.data() + text.size()), (SourceLocation{4, 1}));
}

TEST(Locator, QueriesInAnyOrderMatchABruteForceCount) {
  std::mt19937 random(3);
  std::string text;
  for (int i = 0; i < 5000; ++i) text += "ab\ncd\t\n\n"[random() % 8];
  Locator locator(text.data());
  for (int i = 0; i < 5000; ++i) {
    std::size_t offset = random() % (text.size() + 1);
    if (i % 3) offset = std::min(text.size(), offset / 50 + std::size_t(i) * text.size() / 5000);
    ASSERT_EQ(locator.locate(text.data() + offset), brute_force(text, offset)) << offset;
  }
}

}  // namespace
}  // namespace csgeval::parser
