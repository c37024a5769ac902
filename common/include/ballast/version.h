#pragma once
#include <string>

namespace ballast {
// `git describe --always --dirty` at configure time; recorded in every result's metadata.
const std::string& code_version();
}  // namespace ballast
