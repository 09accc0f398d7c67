#pragma once
/// Reads the CSV tables written by the mpmath scripts in tests/reference/: a header line, then rows of
/// numbers (parsed with strtod, so 17-digit values round-trip exactly).
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cfebi::test {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const
  {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::runtime_error("table has no column " + name);
  }
};

inline Table read_table(const std::string& file_name)
{
  const std::string path = std::string(CFEBI_TEST_DATA_DIR) + "/" + file_name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Table table;
  std::string line;
  std::getline(in, line);
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) table.columns.push_back(name);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::strtod(field.c_str(), nullptr));
    if (row.size() != table.columns.size()) throw std::runtime_error("bad row in " + path + ": " + line);
    table.rows.push_back(std::move(row));
  }
  if (table.rows.empty()) throw std::runtime_error("empty table " + path);
  return table;
}

/// The rows of a table with '#' comment lines (the eigenfunction-matching and interaction tables),
/// each as column name → value (strtod: a text cell such as a case name reads as 0).
inline std::vector<std::map<std::string, double>> read_commented_rows(const std::string& file_name)
{
  const std::string path = std::string(CFEBI_TEST_DATA_DIR) + "/" + file_name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::vector<std::string> columns;
  std::vector<std::map<std::string, double>> out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) fields.push_back(f);
    if (columns.empty()) {
      columns = fields;
      continue;
    }
    if (fields.size() != columns.size()) throw std::runtime_error("bad row in " + path + ": " + line);
    std::map<std::string, double> v;
    for (std::size_t i = 0; i < fields.size(); ++i) v[columns[i]] = std::strtod(fields[i].c_str(), nullptr);
    out.push_back(std::move(v));
  }
  if (out.empty()) throw std::runtime_error("empty table " + path);
  return out;
}

}  // namespace cfebi::test
