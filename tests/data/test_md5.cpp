#include <gtest/gtest.h>

#include <string>

#include "ballast/data/md5.h"
#include "ballast/data/progress.h"

namespace ballast::data {
namespace {

TEST(DataMd5, Rfc1321TestSuite) {
  // RFC 1321, appendix A.5.
  EXPECT_EQ(md5_hex(""), "d41d8cd98f00b204e9800998ecf8427e");
  EXPECT_EQ(md5_hex("a"), "0cc175b9c0f1b6a831c399e269772661");
  EXPECT_EQ(md5_hex("abc"), "900150983cd24fb0d6963f7d28e17f72");
  EXPECT_EQ(md5_hex("message digest"), "f96b697d7cb7938d525a2f31aaf161d0");
  EXPECT_EQ(md5_hex("abcdefghijklmnopqrstuvwxyz"), "c3fcd3d76192e4007dfb496cca67e13b");
  EXPECT_EQ(md5_hex("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789"),
            "d174ab98d277d9f5a5611c2c9f419d9f");
  EXPECT_EQ(md5_hex("12345678901234567890123456789012345678901234567890123456789012345678901234567890"),
            "57edf4a22be3c955ac49da2e2107b67a");
}

TEST(DataMd5, StreamedInOddPiecesEqualsOneShot) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += char('a' + i % 26);
  Md5 streamed;
  for (std::size_t at = 0, step = 1; at < text.size(); at += step, step = step * 3 % 97 + 1)
    streamed.update(std::string_view(text).substr(at, step));
  EXPECT_EQ(streamed.hex_digest(), md5_hex(text));
}

TEST(DataProgress, ShowsPercentRateAndEta) {
  std::ostringstream out;
  ProgressBar bar(&out, "file.csv", std::chrono::milliseconds(0));
  bar.update(512 * 1024, 2 * 1024 * 1024);
  bar.finish();
  const std::string line = out.str();
  EXPECT_NE(line.find("file.csv"), std::string::npos);
  EXPECT_NE(line.find(" 25%"), std::string::npos) << line;
  EXPECT_NE(line.find("512.0 KiB / 2.0 MiB"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA"), std::string::npos) << line;
  ProgressBar silent(nullptr, "x");
  silent.update(1, 2);  // no stream, no output, no crash
}

}  // namespace
}  // namespace ballast::data
