#include "csv_table.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace skate::tools {

CsvTable CsvTable::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  CsvTable t;
  t.file_ = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file");
  std::stringstream header(line);
  std::string name;
  while (std::getline(header, name, ',')) t.index_[name] = static_cast<int>(t.columns_++);
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const char* p = line.c_str();
    size_t count = 0;
    while (true) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p) {
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected a number");
      }
      t.data_.push_back(v);
      ++count;
      if (*end == '\0') break;
      if (*end != ',') {
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected ','");
      }
      p = end + 1;
    }
    if (count != t.columns_) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " +
                               std::to_string(count) + " values, the header has " +
                               std::to_string(t.columns_));
    }
  }
  return t;
}

int CsvTable::Column(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw std::runtime_error(file_ + ": no column '" + name + "'");
  return it->second;
}

}  // namespace skate::tools
