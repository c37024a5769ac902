#pragma once
// The results schema: one layout for every recording, measured, surrogate or simulated.
//
// HDF5 layout (opens in h5py without custom code):
//   /                      attributes: schema ("ballast-recording"), schema_version (int),
//                          source, ballast, test_kind, normal_load [N], repeat, seed,
//                          parameters (JSON text), code_version, note
//   /channels/<name>       1-D float64 dataset, attribute "unit" (SI), all of equal length
// Channel names are the constants in ballast::channel; units are SI (s, N, m, 1).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ballast {

namespace channel {
inline constexpr const char* time = "time";                        // s
inline constexpr const char* normal_force = "normal_force";        // N
inline constexpr const char* vertical_path = "vertical_path";      // m, positive = settlement
inline constexpr const char* shear_path = "shear_path";            // m
inline constexpr const char* shear_force = "shear_force";          // N
inline constexpr const char* plate_tilt = "plate_tilt";            // rad
inline constexpr const char* yielding_ratio = "yielding_ratio";    // 1
inline constexpr const char* sliding_ratio = "sliding_ratio";      // 1
inline constexpr const char* mean_contact_force = "mean_contact_force";  // N
inline constexpr const char* porosity = "porosity";                // 1
inline constexpr const char* inertial_number = "inertial_number";  // 1
}  // namespace channel

// The SI unit a known channel must carry; empty for channels the schema does not name.
std::string expected_unit(const std::string& channel_name);

enum class Source { experiment, surrogate, simulation };
std::string to_string(Source s);
Source source_from_string(const std::string& s);  // throws SchemaError

enum class TestKind { compression, shear };
std::string to_string(TestKind k);
TestKind test_kind_from_string(const std::string& s);  // throws SchemaError

struct RecordingMeta {
  Source source = Source::simulation;
  std::string ballast;         // "calcite" | "kieselkalk" | free text for other materials
  TestKind test_kind = TestKind::compression;
  double normal_load = 0.0;    // N; 0 for compression tests
  int repeat = 0;
  std::uint64_t seed = 0;
  nlohmann::json parameters = nlohmann::json::object();
  std::string code_version;
  std::string note;            // free text, e.g. where a surrogate comes from

  bool is_surrogate() const { return source == Source::surrogate; }
  bool operator==(const RecordingMeta&) const = default;
};

struct Channel {
  std::string name;
  std::string unit;
  std::vector<double> values;
  bool operator==(const Channel&) const = default;
};

class SchemaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Recording {
 public:
  RecordingMeta meta;

  // Adds or replaces a channel. Throws SchemaError when the length differs from existing channels
  // or a schema channel is given a unit other than its SI unit.
  void set(const std::string& name, const std::string& unit, std::vector<double> values);
  bool has(const std::string& name) const;
  const Channel& channel(const std::string& name) const;  // throws SchemaError naming the channel
  const std::vector<double>& values(const std::string& name) const { return channel(name).values; }
  const std::vector<Channel>& channels() const { return channels_; }
  std::size_t length() const { return channels_.empty() ? 0 : channels_.front().values.size(); }

  bool operator==(const Recording&) const = default;

 private:
  std::vector<Channel> channels_;
};

// Writes atomically (temporary name, then rename). Throws SchemaError on failure.
void write_hdf5(const Recording& rec, const std::filesystem::path& path);
// Throws SchemaError naming the file for a missing, truncated, foreign or malformed file.
Recording read_hdf5(const std::filesystem::path& path);
// CSV for people without HDF5 tools: '#'-prefixed metadata lines, a header "name [unit]", rows.
void write_csv(const Recording& rec, const std::filesystem::path& path);

}  // namespace ballast
