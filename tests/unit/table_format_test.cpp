// SPDX-License-Identifier: BSD-3-Clause
// The strict table reader and the atomic writer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "errors.hpp"
#include "table.hpp"
#include "synthetic_tables.hpp"

namespace {

using grainpack::detail::Family;
using grainpack::detail::FormatError;
using grainpack::detail::parse_table;
using grainpack::detail::VersionError;

const std::string kGood =
    "# grainpack-table v1\n"
    "# source: test\n"
    "# rows: 4\n"
    "chi,log10_st,g,g_std,n_runs\n"
    "0.5,-1,0.30,0.01,10\n"
    "0.5,0,0.32,0.01,10\n"
    "1,-1,0.60,0.002,10\n"
    "1,0,0.62,0.002,10\n";

// Expects a FormatError whose message names the file, the line and contains 'why'.
void expect_rejected(const std::string& text, int line, const std::string& why) {
  try {
    parse_table(text, "t.csv");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const FormatError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("t.csv:" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(why), std::string::npos) << msg;
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("test bug: no " + from);
  return s.replace(p, from.size(), to);
}

TEST(TableReaderTest, ReadsAGoodTable) {
  const auto t = parse_table(kGood, "t.csv");
  ASSERT_EQ(t.n_chi(), 2u);
  ASSERT_EQ(t.n_st(), 2u);
  EXPECT_EQ(t.g[t.index(1, 0)], 0.60);
  EXPECT_EQ(t.n_runs[t.index(0, 1)], 10);
  EXPECT_EQ(*t.find_meta("source"), "test");
  EXPECT_EQ(t.log10_st_lo, -1);
  EXPECT_EQ(t.log10_st_hi, 0);
}

TEST(TableReaderTest, RejectsNewerVersion) {
  EXPECT_THROW(parse_table(replace(kGood, "v1", "v3"), "t.csv"), VersionError);
  // v2 (v1 and a family key) reads; a v1 file still does, as family "any".
  EXPECT_EQ(parse_table(replace(kGood, "v1\n", "v2\n# family: dendritic\n"), "t.csv").family, Family::dendritic);
  EXPECT_EQ(parse_table(kGood, "t.csv").family, Family::any);
  expect_rejected(replace(kGood, "v1", "vx"), 1, "bad format version");
  expect_rejected("hello\n", 1, "not a grainpack table");
}

// Binary data was reported as "file does not end with a newline"; a NUL in a field cut the
// message short.
TEST(TableReaderTest, NamesBinaryDataAsSuch) {
  expect_rejected(std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10), 1, "not a grainpack table");
  expect_rejected(std::string("\x1f\x8b\x08\0garbage", 12), 1, "not a grainpack table");
  std::string nul = replace(kGood, "0.32,0.01", "0.32,0.0");
  nul.insert(nul.find("0.32,0.0") + 8, 1, '\0');
  expect_rejected(nul, 6, "NUL byte at column 15");
}

TEST(TableReaderTest, RejectsNonFiniteAndOutOfRangeValues) {
  expect_rejected(replace(kGood, "0.32,0.01", "nan,0.01"), 6, "non-finite");
  expect_rejected(replace(kGood, "0.32,0.01", "inf,0.01"), 6, "non-finite");
  expect_rejected(replace(kGood, "0.32,0.01", "1.5,0.01"), 6, "outside [0, 1]");
  expect_rejected(replace(kGood, "0.32,0.01", "0.32,-0.01"), 6, "negative");
  expect_rejected(replace(kGood, "0.32,0.01,10", "0.32,0.01,2.5"), 6, "not a count");
  expect_rejected(replace(kGood, "0.32,0.01", "0.32x,0.01"), 6, "not a number");
  expect_rejected(replace(kGood, "0.5,0,", "0,0,"), 6, "outside (0, 1]");
  // St axes outside the normal doubles (accepted before: a node at -330 then gave a wrong g at a
  // subnormal St with status 0).
  expect_rejected(replace(replace(kGood, "0.5,-1,", "0.5,-330,"), "1,-1,", "1,-330,"), 5, "outside [-307, 308]");
  expect_rejected(replace(replace(kGood, "0.5,0,", "0.5,400,"), "1,0,", "1,400,"), 6, "outside [-307, 308]");
}

TEST(TableReaderTest, RejectsUnsortedAndDuplicateAxes) {
  expect_rejected(replace(kGood, "0.5,0,0.32", "0.5,-1,0.32"), 6, "duplicate node");
  expect_rejected(replace(kGood, "0.5,0,0.32", "0.5,-2,0.32"), 6, "not sorted");
  expect_rejected(replace(kGood, "1,-1,0.60", "0.4,-1,0.60"), 7, "not sorted");
}

TEST(TableReaderTest, RejectsRaggedRows) {
  expect_rejected(replace(kGood, "0.5,0,0.32,0.01,10", "0.5,0,0.32,0.01"), 6, "expected 5 fields");
  expect_rejected(replace(kGood, "1,0,0.62", "1,0.5,0.62"), 8, "ragged grid");
  const std::string three = replace(replace(kGood, "# rows: 4", "# rows: 3"), "1,0,0.62,0.002,10\n", "");
  expect_rejected(three, 7, "ragged grid");
}

TEST(TableReaderTest, RejectsTruncation) {
  const std::string cut_line = kGood.substr(0, kGood.size() - 1 - 5);  // mid-line, no newline
  expect_rejected(cut_line, 8, "does not end with a newline");
  const std::string cut_row = kGood.substr(0, kGood.find("1,0,0.62"));
  expect_rejected(cut_row, 7, "declares 4 rows, found 3");
  expect_rejected("# grainpack-table v1\n# rows: 4\n", 2, "no column line");
  expect_rejected(replace(kGood, "# rows: 4\n", ""), 7, "'rows' is missing");
  expect_rejected("", 1, "empty file");
}

TEST(TableReaderTest, RejectsMalformedHeaders) {
  expect_rejected(replace(kGood, "# source: test", "# source test"), 2, "not 'key: value'");
  expect_rejected(replace(kGood, "# source: test", "# rows: 4"), 3, "duplicate header key");
  expect_rejected(replace(kGood, "chi,log10_st,g,g_std,n_runs", "chi,st,g"), 4, "expected column line");
  expect_rejected(kGood + "# late: header\n", 9, "after the data");
  expect_rejected(replace(kGood, "0.5,0,0.32,0.01,10\n", "0.5,0,0.32,0.01,10\n\n"), 7, "blank line");
}

TEST(TableReaderTest, NamesTheCauseOfWhatItRefuses) {
  // A byte-order mark is named, not "not a grainpack table".
  expect_rejected("\xEF\xBB\xBF" + kGood, 1, "UTF-8 byte-order mark");
  // A node without replica statistics has no scatter (docs/table_format.md).
  expect_rejected(replace(kGood, "0.5,0,0.32,0.01,10", "0.5,0,0.32,0.017,0"), 6, "g_std = 0.017 with n_runs = 0");
  EXPECT_NO_THROW(parse_table(replace(kGood, "0.5,0,0.32,0.01,10", "0.5,0,0.32,0,0"), "t.csv"));
  // A 10 MB bad token: its first 40 characters and its length, not the whole of it.
  const std::string junk(10'000'000, 'x');
  try {
    parse_table(replace(kGood, "0.5,0,0.32,0.01,10", "0.5,0," + junk + ",0.01,10"), "t.csv");
    ADD_FAILURE() << "accepted";
  } catch (const FormatError& e) {
    const std::string msg = e.what();
    EXPECT_LT(msg.size(), 200u);
    EXPECT_NE(msg.find("(10000000 characters)"), std::string::npos) << msg;
  }
  // A folder is named as one.
  try {
    grainpack::detail::read_table_file("/tmp");
    ADD_FAILURE() << "a folder was read";
  } catch (const grainpack::detail::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp: is a folder, not a table file"), std::string::npos) << e.what();
  }
}

TEST(TableReaderTest, SingleStNodeNeedsAnExtent) {
  const std::string one = "# grainpack-table v1\n# rows: 2\nchi,log10_st,g,g_std,n_runs\n0.5,0,0.3,0,0\n1,0,0.6,0,0\n";
  expect_rejected(one, 5, "needs 'log10_st_extent");
  const auto t = parse_table(replace(one, "# rows", "# log10_st_extent: -3 1\n# rows"), "t.csv");
  EXPECT_EQ(t.log10_st_lo, -3);
  EXPECT_EQ(t.log10_st_hi, 1);
  expect_rejected(replace(one, "# rows", "# log10_st_extent: 1 2\n# rows"), 6, "does not contain");
}

TEST(TableWriterTest, RoundTripsExactly) {
  const auto t = grainpack::test::make_table(7, 5, grainpack::test::smooth_surface);
  const std::string text = grainpack::detail::format_table(t);
  const auto back = parse_table(text, "roundtrip");
  EXPECT_EQ(back.chi, t.chi);
  EXPECT_EQ(back.log10_st, t.log10_st);
  EXPECT_EQ(back.g, t.g);  // shortest round-trip decimal: bit-exact
  EXPECT_EQ(back.g_std, t.g_std);
  EXPECT_EQ(back.n_runs, t.n_runs);
  EXPECT_EQ(grainpack::detail::format_table(back), text);
  // A table without a family is written as v1 (old readers read it); with one, as v2.
  EXPECT_EQ(text.rfind("# grainpack-table v1\n", 0), 0u);
  auto fam = t;
  fam.meta.emplace_back("family", "globular");
  const std::string v2 = grainpack::detail::format_table(fam);
  EXPECT_EQ(v2.rfind("# grainpack-table v2\n", 0), 0u);
  EXPECT_EQ(parse_table(v2, "v2").family, Family::globular);
}

TEST(TableWriterTest, AtomicWriteReplacesAndLeavesNoTemporary) {
  namespace fs = std::filesystem;
  const std::string p = grainpack::test::temp_path("atomic.csv");
  grainpack::detail::write_table_file(p, grainpack::test::make_table(3, 2, grainpack::test::smooth_surface));
  grainpack::detail::write_table_file(p, grainpack::test::make_table(4, 2, grainpack::test::smooth_surface));
  EXPECT_EQ(grainpack::detail::read_table_file(p).n_chi(), 4u);
  for (const auto& e : fs::directory_iterator(fs::path(p).parent_path()))
    EXPECT_EQ(e.path().string().find("atomic.csv.tmp"), std::string::npos) << e.path();
  // A failing write (folder missing) throws and does not touch anything.
  EXPECT_THROW(grainpack::detail::write_table_file("/nonexistent/dir/x.csv",
                                                   grainpack::test::make_table(3, 2, grainpack::test::smooth_surface)),
               grainpack::detail::IoError);
  // The writer refuses data the reader would reject.
  auto bad = grainpack::test::make_table(3, 2, grainpack::test::smooth_surface);
  bad.g[0] = std::nan("");
  EXPECT_THROW(grainpack::detail::write_table_file(p, bad), FormatError);
  EXPECT_EQ(grainpack::detail::read_table_file(p).n_chi(), 4u);
}

TEST(TableReaderTest, MissingFileIsAnIoErrorNamingThePath) {
  try {
    grainpack::detail::read_table_file("/nonexistent/table.csv");
    FAIL();
  } catch (const grainpack::detail::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/table.csv"), std::string::npos);
  }
}

}  // namespace
