// thingicsg/expected.json against the corpus's manifest: every model with an OpenSCAD reference
// is accounted for, at least 95 % of them (those whose input files are all in the corpus) are
// expected to match, and every other status comes with a concrete reason. (The runner checks the statuses themselves; this checks the claims.)
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "tests/e2e/support.hpp"

namespace csgeval::e2e {
namespace {

// The (model, status, reason) entries of expected.json and the (model, reference status) pairs of
// the manifest, read with regular expressions: both files are flat and machine-written.
struct Entry {
  std::string status, reason;
};

std::map<std::string, Entry> expected_entries() {
  const std::string text = slurp(fs::path(CSGEVAL_SOURCE_DIR) / "thingicsg" / "expected.json");
  std::map<std::string, Entry> out;
  const std::regex entry(R"re("([^"]+\.csg)"\s*:\s*\{\s*"status"\s*:\s*"([a-z]+)"(?:\s*,\s*"reason"\s*:\s*"((?:[^"\\]|\\.)*)")?)re");
  for (std::sregex_iterator it(text.begin(), text.end(), entry), end; it != end; ++it)
    out[(*it)[1]] = {(*it)[2], (*it)[3]};
  return out;
}

std::map<std::string, std::string> manifest_statuses() {
  const fs::path manifest = fs::path(CSGEVAL_CORPUS_DIR) / "manifest.json";
  std::map<std::string, std::string> out;
  if (!fs::exists(manifest)) return out;
  const std::string text = slurp(manifest);
  const std::regex model(R"re("csg"\s*:\s*"([^"]+)")re"), status(R"re("ref"\s*:\s*\{\s*"status"\s*:\s*"([^"]+)")re");
  std::sregex_iterator m(text.begin(), text.end(), model), end;
  for (; m != end; ++m) {
    std::smatch s;
    const std::string rest = text.substr(size_t(m->position() + m->length()));
    if (std::regex_search(rest, s, status)) out[(*m)[1]] = s[1];
  }
  return out;
}

TEST(Expected, EveryStatusIsKnownAndEveryNonMatchHasAReason) {
  const auto entries = expected_entries();
  ASSERT_FALSE(entries.empty());
  const std::set<std::string> known = {"match", "valid", "differs", "unsupported", "error", "timeout", "skipped"};
  for (const auto& [model, e] : entries) {
    EXPECT_TRUE(known.count(e.status)) << model << ": " << e.status;
    if (e.status != "match" && e.status != "valid") {
      EXPECT_GE(e.reason.size(), 40u) << model << ": needs a concrete reason";
    }
  }
}

TEST(Expected, AtLeast95PercentOfTheModelsWithAReferenceMatch) {
  const auto statuses = manifest_statuses();
  if (statuses.empty()) GTEST_SKIP() << "no corpus at " << CSGEVAL_CORPUS_DIR;
  const auto entries = expected_entries();
  size_t with_reference = 0, matching = 0;
  for (const auto& [model, status] : statuses) {
    if (status != "ok" && status != "empty" && status != "2d") continue;
    const auto it = entries.find(model);
    ASSERT_NE(it, entries.end()) << model << " is not in expected.json";
    if (it->second.status == "skipped") continue;  // its input files are not in the corpus
    ++with_reference;
    matching += it->second.status == "match";
  }
  for (const auto& [model, e] : entries) EXPECT_TRUE(statuses.count(model)) << model << " is not in the manifest";
  ASSERT_GT(with_reference, 0u);
  EXPECT_GE(double(matching) / double(with_reference), 0.95) << matching << " of " << with_reference;
}

}  // namespace
}  // namespace csgeval::e2e
