#include "ballast/analysis/recording_analysis.h"

#include "ballast/analysis/error.h"
#include "ballast/analysis/statistics.h"
#include "ballast/version.h"

namespace ballast::analysis {
namespace {

std::span<const double> channel_of(const Recording& r, const std::string& name, const char* channel) {
  if (!r.has(channel)) throw AnalysisError(name + ": no channel '" + channel + "' (expected by the results schema)");
  return r.values(channel);
}

RecordingMeta median_meta(const std::vector<Recording>& inputs, const nlohmann::json& parameters,
                          const std::string& note) {
  RecordingMeta m = inputs.front().meta;
  m.repeat = 0;
  m.seed = 0;
  m.parameters = parameters;
  m.code_version = code_version();
  m.note = note;
  return m;
}

}  // namespace

ForcePathSeries force_path_of(const Recording& r, const std::string& name) {
  return {channel_of(r, name, channel::time), channel_of(r, name, channel::normal_force),
          channel_of(r, name, channel::vertical_path)};
}

ShearSeries shear_series_of(const Recording& r, const std::string& name) {
  return {channel_of(r, name, channel::shear_path), channel_of(r, name, channel::shear_force),
          channel_of(r, name, channel::vertical_path),
          r.has(channel::normal_force) ? r.values(channel::normal_force) : std::span<const double>()};
}

void require_one_group(const std::vector<Recording>& recordings, const std::vector<std::string>& names,
                       TestKind kind) {
  if (recordings.empty()) throw AnalysisError("no recordings given");
  const RecordingMeta& first = recordings.front().meta;
  for (std::size_t k = 0; k < recordings.size(); ++k) {
    const RecordingMeta& m = recordings[k].meta;
    const std::string& name = names.at(k);
    if (m.test_kind != kind)
      throw AnalysisError(name + ": test_kind is '" + to_string(m.test_kind) + "', expected '" + to_string(kind) + "'");
    if (m.ballast != first.ballast)
      throw AnalysisError(name + ": ballast is '" + m.ballast + "' but " + names.front() + " has '" + first.ballast +
                          "' (a median mixes one ballast only)");
    if (kind == TestKind::shear && m.normal_load != first.normal_load)
      throw AnalysisError(name + ": normal_load is " + std::to_string(m.normal_load) + " N but " + names.front() +
                          " has " + std::to_string(first.normal_load) + " N (a shear median is per normal load)");
  }
}

Recording to_recording(const TimeShiftedMedian& m, const std::vector<Recording>& inputs,
                       const nlohmann::json& parameters) {
  Recording r;
  r.meta = median_meta(inputs, parameters,
                       "time-shifted median (DTW) of " + std::to_string(inputs.size()) + " compression tests");
  r.set(channel::time, "s", m.time);
  r.set(channel::normal_force, "N", m.force);
  r.set(channel::vertical_path, "m", m.path);
  return r;
}

Recording to_recording(const ShearMedian& m, const std::vector<Recording>& inputs, const nlohmann::json& parameters) {
  Recording r;
  r.meta = median_meta(inputs, parameters,
                       "pointwise median over shear path of " + std::to_string(inputs.size()) + " shear tests");
  r.set(channel::shear_path, "m", m.shear_path);
  r.set(channel::shear_force, "N", m.shear_force);
  r.set(channel::vertical_path, "m", m.vertical_path);
  if (!m.normal_force.empty()) r.set(channel::normal_force, "N", m.normal_force);
  r.set("contributors", "1", m.contributors);
  return r;
}

double normal_load_of(const Recording& r, const std::string& name) {
  if (r.meta.normal_load > 0) return r.meta.normal_load;
  if (r.has(channel::normal_force)) return median(r.values(channel::normal_force));
  throw AnalysisError(name + ": normal_load is not set and there is no normal_force channel (phi needs the load)");
}

}  // namespace ballast::analysis
