#pragma once
// A numeric CSV file in memory: a header row of names, then rows of numbers (the logs skate-sim
// and skate-host write). Throws std::runtime_error naming file and line on malformed input.

#include <string>
#include <unordered_map>
#include <vector>

namespace skate::tools {

class CsvTable {
 public:
  static CsvTable Load(const std::string& path);
  int Column(const std::string& name) const;  // throws naming the file when absent
  bool Has(const std::string& name) const { return index_.count(name) != 0; }
  double At(size_t row, int column) const { return data_[row * columns_ + column]; }
  double At(size_t row, const std::string& name) const { return At(row, Column(name)); }
  size_t rows() const { return columns_ == 0 ? 0 : data_.size() / columns_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  size_t columns_{0};
  std::unordered_map<std::string, int> index_;
  std::vector<double> data_;
};

}  // namespace skate::tools
