#pragma once
#include <string>
#include <string_view>

namespace ballast::data {

struct DecodedText {
  std::string utf8;
  std::string encoding;  // "utf-8", "utf-8-bom", "utf-16le", "utf-16be", "latin-1"
};

// BOMs decide; without one, valid UTF-8 is taken as such and anything else as Latin-1 (the usual
// encoding of older German Windows exports).
DecodedText decode_text(std::string_view bytes);
bool is_valid_utf8(std::string_view bytes);

}  // namespace ballast::data
