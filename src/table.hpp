// SPDX-License-Identifier: BSD-3-Clause
// The grainpack table format v1 and v2 (docs/table_format.md): strict reader and atomic writer.
#ifndef GRAINPACK_SRC_TABLE_HPP
#define GRAINPACK_SRC_TABLE_HPP

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace grainpack::detail {

// v2 = v1 plus a required 'family' header key; v1 files still read (their family is "any").
inline constexpr int kTableFormatVersion = 2;

// The grain family a table is made for: our packings do not collapse on chi across families.
enum class Family { any = 0, dendritic = 1, globular = 2 };
const char* family_name(Family f);
// The family named "any", "dendritic" or "globular"; false for any other name.
bool family_from_name(std::string_view name, Family& f);
inline constexpr std::string_view kTableColumns = "chi,log10_st,g,g_std,n_runs";

struct TableData {
  std::vector<double> chi;       // strictly increasing, >= 2 nodes, in (0, 1]
  std::vector<double> log10_st;  // strictly increasing, >= 1 node
  // Node data, St-major: index j * chi.size() + i for (chi[i], log10_st[j]).
  std::vector<double> g, g_std;
  std::vector<int> n_runs;
  // Range of log10 St over which the table applies. Equal to the axis ends when the axis has
  // two or more nodes; given by the header key log10_st_extent when it has one.
  double log10_st_lo = 0, log10_st_hi = 0;
  // Header keys in file order (without the format line and without 'rows').
  std::vector<std::pair<std::string, std::string>> meta;
  // From the 'family' header key (any: none given, a v1 file or a correlation across families).
  Family family = Family::any;

  std::size_t n_chi() const { return chi.size(); }
  std::size_t n_st() const { return log10_st.size(); }
  std::size_t index(std::size_t i, std::size_t j) const { return j * chi.size() + i; }
  const std::string* find_meta(std::string_view key) const;
  // The header as it is written, one "key: value" per line.
  std::string provenance() const;
};

// Parses table text; 'name' (a file path or "<builtin>") prefixes every error message, as in
// "tables/x.csv:12: expected 5 fields, found 4". Throws FormatError or VersionError.
TableData parse_table(std::string_view text, const std::string& name);
// Reads and parses a file. Throws IoError, FormatError, VersionError.
TableData read_table_file(const std::string& path);
// Serialises (shortest round-trip decimal for every number) after validating the data.
std::string format_table(const TableData& table);
// Writes atomically: a temporary file in the same folder, flushed and fsync'ed, then renamed
// over the target, so a reader sees the old table or the new one, never a part. Throws IoError.
void write_table_file(const std::string& path, const TableData& table);
void write_file_atomic(const std::string& path, std::string_view content);

}  // namespace grainpack::detail

#endif  // GRAINPACK_SRC_TABLE_HPP
