#pragma once
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace ballast::data {

// Any failure in fetching, parsing or generating recordings; what() says where and what was expected.
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A defect at a place in a text file. line and column are 1-based; column 0 means the whole line.
class ParseError : public DataError {
 public:
  ParseError(std::filesystem::path file, std::size_t line, std::size_t column, const std::string& message);
  const std::filesystem::path& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }

 private:
  std::filesystem::path file_;
  std::size_t line_, column_;
};

}  // namespace ballast::data
