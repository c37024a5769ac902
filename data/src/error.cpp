#include "ballast/data/error.h"

namespace ballast::data {

namespace {
std::string located(const std::filesystem::path& file, std::size_t line, std::size_t column,
                    const std::string& message) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) about a chain of operator+ here.
  std::string where = file.string();
  where += ':';
  where += std::to_string(line);
  if (column > 0) {
    where += ':';
    where += std::to_string(column);
  }
  where += ": ";
  where += message;
  return where;
}
}  // namespace

ParseError::ParseError(std::filesystem::path file, std::size_t line, std::size_t column,
                       const std::string& message)
    : DataError(located(file, line, column, message)), file_(std::move(file)), line_(line), column_(column) {}

}  // namespace ballast::data
