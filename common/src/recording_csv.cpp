#include <cstdio>
#include <sstream>

#include "ballast/atomic_file.h"
#include "ballast/recording.h"

namespace ballast {

void write_csv(const Recording& rec, const std::filesystem::path& path) {
  std::ostringstream out;
  const RecordingMeta& m = rec.meta;
  out << "# source: " << to_string(m.source) << "\n"
      << "# ballast: " << m.ballast << "\n"
      << "# test_kind: " << to_string(m.test_kind) << "\n"
      << "# normal_load [N]: " << m.normal_load << "\n"
      << "# repeat: " << m.repeat << "\n"
      << "# seed: " << m.seed << "\n"
      << "# code_version: " << m.code_version << "\n"
      << "# parameters: " << m.parameters.dump() << "\n";
  if (!m.note.empty()) out << "# note: " << m.note << "\n";
  const auto& chans = rec.channels();
  for (size_t c = 0; c < chans.size(); ++c)
    out << (c ? "," : "") << chans[c].name << " [" << chans[c].unit << "]";
  out << "\n";
  char buf[32];
  for (size_t i = 0; i < rec.length(); ++i) {
    for (size_t c = 0; c < chans.size(); ++c) {
      // 17 significant digits: the CSV round-trips doubles exactly.
      std::snprintf(buf, sizeof buf, "%.17g", chans[c].values[i]);
      out << (c ? "," : "") << buf;
    }
    out << "\n";
  }
  write_text_atomically(path, out.str());
}

}  // namespace ballast
