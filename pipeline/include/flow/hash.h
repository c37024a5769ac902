#pragma once
// SHA-256 content digests: files are identified by content, never by time stamp, and the hex form
// can be checked with sha256sum.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct evp_md_ctx_st;

namespace flow {

using Digest = std::array<std::uint8_t, 32>;

std::string to_hex(const Digest& digest);
std::optional<Digest> digest_from_hex(std::string_view hex);

class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;
  void update(std::string_view bytes);
  // Separates fields so that ("ab","c") and ("a","bc") hash differently.
  void field(std::string_view bytes);
  Digest finish();

 private:
  evp_md_ctx_st* ctx_;
};

Digest hash_bytes(std::string_view bytes);

}  // namespace flow
