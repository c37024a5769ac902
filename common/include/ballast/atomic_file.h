#pragma once
// Outputs appear complete or not at all: write under a temporary name beside the target, then rename.
#include <filesystem>
#include <functional>
#include <string>

namespace ballast {

// Calls write(tmp) with a temporary path in the target's directory, then renames tmp to path.
// On any exception the temporary file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// Writes text atomically.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace ballast
