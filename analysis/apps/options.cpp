#include "options.h"

#include <chrono>
#include <cstdio>

#include "ballast/analysis/error.h"
#include "ballast/atomic_file.h"
#include "ballast/config.h"

namespace ballast::analysis::cli {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void require_pair(const std::vector<double>& v, const char* option) {
  if (v.size() != 2 || !(v[0] < v[1]))
    throw AnalysisError(std::string(option) + " needs two increasing numbers, e.g. '15 25'");
}

}  // namespace

void AlignmentFlags::add_to(CLI::App& app) {
  app.add_option("--search", search, "DTW search: fast (FastDTW, the paper's toolbox), exact or band")
      ->check(CLI::IsMember({"fast", "exact", "band"}))
      ->capture_default_str();
  app.add_option("--radius", radius, "FastDTW radius or band half-width [samples]")->capture_default_str();
  app.add_option("--cost", cost, "local cost: absolute or squared")
      ->check(CLI::IsMember({"absolute", "squared"}))
      ->capture_default_str();
  app.add_option("--step-pattern", step, "symmetric1 or symmetric2")
      ->check(CLI::IsMember({"symmetric1", "symmetric2"}))
      ->capture_default_str();
  app.add_option("--run-value", run_value,
                 "value standing for a reference sample matched to several samples: mean, first or last")
      ->check(CLI::IsMember({"mean", "first", "last"}))
      ->capture_default_str();
  app.add_flag("--keep-path-offsets", keep_path_offsets,
               "do not subtract each test's first vertical path sample before the median");
}

TimeShiftOptions AlignmentFlags::resolve() const {
  TimeShiftOptions o;
  o.method.search = search_from_string(search);
  o.method.radius = radius;
  o.method.dtw.cost = cost == "squared" ? LocalCost::squared : LocalCost::absolute;
  o.method.dtw.step = step == "symmetric2" ? StepPattern::symmetric2 : StepPattern::symmetric1;
  o.run_value = run_value_from_string(run_value);
  o.zero_paths = !keep_path_offsets;
  return o;
}

void WindowFlags::add_compression_to(CLI::App& app) {
  b_window = app.add_option("--B-window", b_window_kn, "force window of B on loading branches [kN]")
                 ->expected(2)
                 ->capture_default_str();
  settlement = app.add_option("--settlement-force", settlement_force_kn,
                              "force at which successive loading branches are compared [kN]")
                   ->capture_default_str();
}

void WindowFlags::add_shear_to(CLI::App& app) {
  shear_window = app.add_option("--shear-window", shear_window_mm, "shear path window of psi and phi [mm]")
                     ->expected(2)
                     ->capture_default_str();
}

void WindowFlags::add_study_to(CLI::App& app) {
  app.add_option("--study", study,
                 "study configuration (config/paper.json): windows follow its load programme unless given");
  app.add_option("--profile", profile, "profile of --study");
}

CompressionSettings WindowFlags::compression() const {
  CompressionSettings s;
  std::vector<double> window{b_window_kn[0] * 1e3, b_window_kn[1] * 1e3};
  double at = settlement_force_kn * 1e3;
  if (!study.empty()) {
    const Study st = load_study(study, profile);
    const std::vector<double>& levels = st.compression.levels;
    if (levels.size() < 4)
      throw AnalysisError(study + ": compression.levels has " + std::to_string(levels.size()) +
                          " levels; deriving windows needs at least 4");
    // The paper's 15..25 kN are the second and fourth of its levels; 17.5 kN lies between the
    // second and third, on a ramp rather than in a hold.
    if (b_window == nullptr || b_window->count() == 0) window = {levels[1], levels[3]};
    if (settlement == nullptr || settlement->count() == 0) at = (levels[1] + levels[2]) / 2;
  }
  require_pair(window, "--B-window");
  s.force_lo = window[0];
  s.force_hi = window[1];
  s.settlement_force = at;
  return s;
}

ShearWindow WindowFlags::shear() const {
  std::vector<double> w{shear_window_mm[0] * 1e-3, shear_window_mm[1] * 1e-3};
  if (!study.empty() && (shear_window == nullptr || shear_window->count() == 0)) {
    const Study st = load_study(study, profile);
    w = {st.shear.path / 2, st.shear.path * 5 / 6};  // 15 and 25 of the paper's 30 mm
  }
  require_pair(w, "--shear-window");
  return {w[0], w[1]};
}

Inputs read_all(const std::vector<std::string>& files) {
  Inputs in;
  in.files = files;
  for (const std::string& f : files) in.recordings.push_back(read_hdf5(f));
  return in;
}

void write_json(const std::string& path, const nlohmann::json& doc) { write_text_atomically(path, doc.dump(2) + "\n"); }

Progress::Progress(std::string what, std::size_t total) : what_(std::move(what)), total_(total), start_(now_s()) {}

void Progress::step() {
  ++done_;
  const double elapsed = now_s() - start_;
  const double eta = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
  std::fprintf(stderr, "[%zu/%zu] %s, %.1f s, ETA %.1f s\n", done_, total_, what_.c_str(), elapsed, eta);
}

}  // namespace ballast::analysis::cli
