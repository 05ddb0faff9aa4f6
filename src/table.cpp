// SPDX-License-Identifier: BSD-3-Clause
// Reader and writer of grainpack table files.
#include "table.hpp"

#include "file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "errors.hpp"

namespace grainpack::detail {
namespace {

// log10 of the smallest and largest normal doubles, rounded inwards.
constexpr double kLog10StMin = -307.0, kLog10StMax = 308.0;

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& why) {
  throw FormatError(name + ":" + std::to_string(line) + ": " + why);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// A value as an error message shows it: quoted, and cut to its first 40 characters when longer
// (a megabyte of junk in one field is not echoed back whole).
std::string shown(std::string_view v) {
  constexpr std::size_t kMax = 40;
  std::string out(1, '\'');
  out.append(v.data(), std::min(v.size(), kMax));
  if (v.size() <= kMax) return out.append(1, '\'');
  return out.append("...' (").append(std::to_string(v.size())).append(" characters)");
}

// Parses a whole field as a double; rejects trailing characters, empty fields, NaN and inf.
double parse_number(std::string_view field, const std::string& name, std::size_t line,
                    const char* column) {
  field = trim(field);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || ptr != field.data() + field.size())
    fail(name, line, std::string("column ") + column + ": " + shown(field) + " is not a number");
  if (!std::isfinite(v))
    fail(name, line, std::string("column ") + column + ": non-finite value " + shown(field));
  return v;
}

std::string number(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ptr);
}

struct Row {
  double chi, lst, g, g_std;
  int n_runs;
  std::size_t line;
};

}  // namespace

const std::string* TableData::find_meta(std::string_view key) const {
  for (const auto& [k, v] : meta)
    if (k == key) return &v;
  return nullptr;
}

std::string TableData::provenance() const {
  std::string out;
  for (const auto& [k, v] : meta) out += k + ": " + v + "\n";
  return out;
}

const char* family_name(Family f) {
  switch (f) {
    case Family::dendritic: return "dendritic";
    case Family::globular: return "globular";
    case Family::any: break;
  }
  return "any";
}

bool family_from_name(std::string_view name, Family& f) {
  for (Family k : {Family::any, Family::dendritic, Family::globular})
    if (name == family_name(k)) {
      f = k;
      return true;
    }
  return false;
}

TableData parse_table(std::string_view text, const std::string& name) {
  TableData t;
  if (text.empty()) fail(name, 1, "empty file");
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
    fail(name, 1, "starts with a UTF-8 byte-order mark; a grainpack table is plain ASCII (save it without the mark)");
  // Binary or foreign data is named as such first, not by whatever defect comes to light next.
  constexpr std::string_view magic = "# grainpack-table v";
  if (text.substr(0, magic.size()) != magic)
    fail(name, 1, "not a grainpack table (first line must be '# grainpack-table v1' or 'v2')");
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n'));
    const std::size_t bol = text.rfind('\n', nul);
    const std::size_t col = bol == std::string_view::npos ? nul + 1 : nul - bol;
    fail(name, line, "NUL byte at column " + std::to_string(col) + ": not a text table (binary or corrupt file)");
  }
  if (text.back() != '\n')
    fail(name, 1 + static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
         "file does not end with a newline (truncated?)");
  std::vector<Row> rows;
  long declared_rows = -1;
  bool have_extent = false, seen_columns = false, have_family = false;
  int version = 0;
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      std::string_view vs = line.substr(magic.size());
      const auto [p, ec] = std::from_chars(vs.data(), vs.data() + vs.size(), version);
      if (ec != std::errc() || p != vs.data() + vs.size() || version < 1)
        fail(name, 1, "bad format version " + shown(vs));
      if (version > kTableFormatVersion)
        throw VersionError(name + ":1: table format v" + std::to_string(version) +
                           " is newer than this library reads (v" +
                           std::to_string(kTableFormatVersion) + ")");
      continue;
    }
    if (line.empty()) fail(name, line_no, "blank line");
    if (line.front() == '#') {
      if (seen_columns) fail(name, line_no, "header line after the data started");
      std::string_view body = trim(line.substr(1));
      const std::size_t colon = body.find(':');
      if (colon == std::string_view::npos || colon == 0)
        fail(name, line_no, "header line is not 'key: value'");
      std::string key(trim(body.substr(0, colon)));
      std::string value(trim(body.substr(colon + 1)));
      if (t.find_meta(key) || (key == "rows" && declared_rows >= 0))
        fail(name, line_no, "duplicate header key '" + key + "'");
      if (key == "rows") {
        const auto [p, ec] =
            std::from_chars(value.data(), value.data() + value.size(), declared_rows);
        if (ec != std::errc() || p != value.data() + value.size() || declared_rows < 1)
          fail(name, line_no, "'rows' must be a positive integer, got " + shown(value));
        continue;
      }
      if (key == "log10_st_extent") {
        std::istringstream in(value);
        std::string a, b, extra;
        in >> a >> b;
        if (a.empty() || b.empty() || (in >> extra))
          fail(name, line_no, "log10_st_extent needs two numbers 'lo hi'");
        t.log10_st_lo = parse_number(a, name, line_no, "log10_st_extent");
        t.log10_st_hi = parse_number(b, name, line_no, "log10_st_extent");
        if (!(t.log10_st_lo >= kLog10StMin && t.log10_st_hi <= kLog10StMax))
          fail(name, line_no, "log10_st_extent outside [-307, 308] (St must be a normal double)");
        if (!(t.log10_st_lo <= t.log10_st_hi))
          fail(name, line_no, "log10_st_extent lo > hi");
        have_extent = true;
      }
      if (key == "family") {
        if (!family_from_name(value, t.family))
          fail(name, line_no, "family must be dendritic, globular or any, got " + shown(value));
        have_family = true;
      }
      t.meta.emplace_back(std::move(key), std::move(value));
      continue;
    }
    if (!seen_columns) {
      if (trim(line) != kTableColumns)
        fail(name, line_no, "expected column line '" + std::string(kTableColumns) + "', got " + shown(line));
      seen_columns = true;
      continue;
    }
    std::string_view f[5];
    std::size_t nf = 0, start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      if (nf < 5) f[nf] = line.substr(start, comma - start);
      ++nf;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (nf != 5) fail(name, line_no, "expected 5 fields, found " + std::to_string(nf));
    Row r{};
    r.line = line_no;
    r.chi = parse_number(f[0], name, line_no, "chi");
    r.lst = parse_number(f[1], name, line_no, "log10_st");
    // St itself must be a normal double: a node at 10^-330 or 10^400 cannot be looked up.
    if (!(r.lst >= kLog10StMin && r.lst <= kLog10StMax))
      fail(name, line_no, "log10_st = " + number(r.lst) + " outside [-307, 308] (St must be a normal double)");
    r.g = parse_number(f[2], name, line_no, "g");
    r.g_std = parse_number(f[3], name, line_no, "g_std");
    const double runs = parse_number(f[4], name, line_no, "n_runs");
    if (!(r.chi > 0 && r.chi <= 1))
      fail(name, line_no, "chi = " + number(r.chi) + " outside (0, 1]");
    if (!(r.g >= 0 && r.g <= 1)) fail(name, line_no, "g = " + number(r.g) + " outside [0, 1]");
    if (!(r.g_std >= 0)) fail(name, line_no, "g_std = " + number(r.g_std) + " is negative");
    if (runs == 0 && r.g_std != 0)
      fail(name, line_no, "g_std = " + number(r.g_std) + " with n_runs = 0: a node with no replica statistics has g_std 0 (docs/table_format.md)");
    if (!(runs >= 0 && runs == std::floor(runs) && runs < 1e9))
      fail(name, line_no, "n_runs = " + number(runs) + " is not a count");
    r.n_runs = static_cast<int>(runs);
    if (!rows.empty()) {
      const Row& p = rows.back();
      if (r.chi < p.chi || (r.chi == p.chi && r.lst <= p.lst))
        fail(name, line_no,
             (r.chi == p.chi && r.lst == p.lst ? std::string("duplicate node")
                                               : std::string("rows not sorted by (chi, log10_st)")) +
                 " at chi = " + number(r.chi) + ", log10_st = " + number(r.lst));
    }
    rows.push_back(r);
  }
  if (!seen_columns) fail(name, line_no, "no column line: file truncated in the header");
  if (declared_rows < 0) fail(name, line_no, "header key 'rows' is missing");
  if (static_cast<long>(rows.size()) != declared_rows)
    fail(name, line_no, "header declares " + std::to_string(declared_rows) + " rows, found " +
                            std::to_string(rows.size()) + " (truncated?)");
  // Axes from the first chi block; every block must repeat them exactly (no ragged grid).
  for (const Row& r : rows) {
    if (r.chi != rows.front().chi) break;
    t.log10_st.push_back(r.lst);
  }
  const std::size_t ns = t.log10_st.size();
  if (rows.size() % ns != 0)
    fail(name, rows.back().line, "ragged grid: " + std::to_string(rows.size()) +
                                     " rows are not a multiple of " + std::to_string(ns) +
                                     " St nodes");
  const std::size_t nc = rows.size() / ns;
  if (nc < 2) fail(name, rows.back().line, "the chi axis needs at least 2 nodes");
  t.chi.resize(nc);
  t.g.resize(nc * ns);
  t.g_std.resize(nc * ns);
  t.n_runs.resize(nc * ns);
  for (std::size_t i = 0; i < nc; ++i) {
    t.chi[i] = rows[i * ns].chi;
    for (std::size_t j = 0; j < ns; ++j) {
      const Row& r = rows[i * ns + j];
      if (r.chi != t.chi[i] || r.lst != t.log10_st[j])
        fail(name, r.line, "ragged grid: expected node chi = " + number(t.chi[i]) +
                               ", log10_st = " + number(t.log10_st[j]));
      t.g[t.index(i, j)] = r.g;
      t.g_std[t.index(i, j)] = r.g_std;
      t.n_runs[t.index(i, j)] = r.n_runs;
    }
  }
  if (version >= 2 && !have_family)
    fail(name, line_no, "a v2 table needs the header key 'family: dendritic|globular|any'");
  if (ns == 1) {
    if (!have_extent)
      fail(name, line_no, "a table with one St node needs 'log10_st_extent: lo hi'");
    if (!(t.log10_st_lo <= t.log10_st[0] && t.log10_st[0] <= t.log10_st_hi))
      fail(name, line_no, "log10_st_extent does not contain the St node");
  } else {
    if (have_extent && (t.log10_st_lo != t.log10_st.front() || t.log10_st_hi != t.log10_st.back()))
      fail(name, line_no, "log10_st_extent disagrees with the St axis ends");
    t.log10_st_lo = t.log10_st.front();
    t.log10_st_hi = t.log10_st.back();
  }
  return t;
}

TableData read_table_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(path + ": is a folder, not a table file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open for reading");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw IoError(path + ": read error");
  return parse_table(buf.str(), path);
}

std::string format_table(const TableData& t) {
  const std::size_t nc = t.n_chi(), ns = t.n_st();
  if (nc < 2 || ns < 1 || t.g.size() != nc * ns || t.g_std.size() != nc * ns ||
      t.n_runs.size() != nc * ns)
    throw FormatError("format_table: inconsistent table sizes");
  // v2 when the table names its family, else v1: what a v1 reader can read stays v1.
  const bool v2 = t.find_meta("family") != nullptr;
  std::string out = std::string("# grainpack-table v") + (v2 ? "2" : "1") + "\n";
  for (const auto& [k, v] : t.meta) {
    if (k == "log10_st_extent") continue;
    out += "# " + k + ": " + v + "\n";
  }
  if (ns == 1) out += "# log10_st_extent: " + number(t.log10_st_lo) + " " + number(t.log10_st_hi) + "\n";
  out += "# rows: " + std::to_string(nc * ns) + "\n";
  out += std::string(kTableColumns) + "\n";
  for (std::size_t i = 0; i < nc; ++i)
    for (std::size_t j = 0; j < ns; ++j) {
      const std::size_t k = t.index(i, j);
      out += number(t.chi[i]) + "," + number(t.log10_st[j]) + "," + number(t.g[k]) + "," +
             number(t.g_std[k]) + "," + std::to_string(t.n_runs[k]) + "\n";
    }
  parse_table(out, "<format_table>");  // never write what the reader would reject
  return out;
}

void write_file_atomic(const std::string& path, std::string_view content) {
  fileio::write_file_atomic<IoError>(path, content);
}

void write_table_file(const std::string& path, const TableData& table) {
  write_file_atomic(path, format_table(table));
}

}  // namespace grainpack::detail
