#pragma once
// MD5 (RFC 1321), streamed: Zenodo publishes MD5 checksums, and hashing while downloading avoids
// a second pass over large files.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ballast::data {

class Md5 {
 public:
  Md5();
  void update(const void* bytes, std::size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  // Lower-case hex digest. Finishes the hash: call once.
  std::string hex_digest();

 private:
  void block(const std::uint8_t* p);
  std::array<std::uint32_t, 4> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::uint64_t length_ = 0;  // bytes fed so far
};

std::string md5_hex(std::string_view text);
// Throws DataError naming the file when it cannot be read.
std::string md5_file(const std::filesystem::path& path);

}  // namespace ballast::data
