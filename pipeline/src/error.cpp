#include "flow/error.h"

namespace flow {

std::string Location::str() const {
  std::string out = file;
  if (line == 0) return out;
  out.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
  return out;
}

void fail_at(const Location& where, const std::string& message) {
  std::string text = where.str();
  text.append(": ").append(message);
  throw Error(text);
}

}  // namespace flow
