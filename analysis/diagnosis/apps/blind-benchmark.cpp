// The blind benchmark of the discrepancy diagnosis (issue 11): one concealed case per mechanism
// plus a null case, each generated, diagnosed blind and scored.
#include <cstdio>
#include <fstream>

#include <CLI/CLI.hpp>

#include "ballast/analysis/diagnosis/blind_benchmark.h"
#include "ballast/atomic_file.h"
#include "noise_options.h"
#include "refit_options.h"
#include "study_options.h"

using namespace ballast;
using namespace ballast::analysis::diagnosis;

int main(int argc, char** argv) {
  CLI::App app{"Blind benchmark of the discrepancy diagnosis: plant each mechanism (and nothing) in concealed "
               "recordings, diagnose them blind, score against the hidden truth."};
  std::string model = "calcite_cdm", work = "results/blind";
  StudyOptions study_options;
  study_options.profile = "quick";
  std::string cases_file, tests = "compression", report;
  std::vector<std::uint64_t> seeds = {1, 2, 3}, plant_seeds = {101, 102, 103};
  study_options.add_to(app);
  app.add_option("--model", model, "the study's model the diagnosis starts from, where a case names none")->capture_default_str();
  app.add_option("--cases", cases_file,
                 "JSON {\"cases\": [{\"name\", \"mechanism\", \"parameters\", \"model\" (default: --model)}], "
                 "\"steps\": {...}, \"mechanisms\": [...]}, e.g. analysis/diagnosis/blind-cases.json")
      ->required();
  app.add_option("--tests", tests, "compression | all (compression and shear at every normal load)")->capture_default_str();
  app.add_option("--seeds", seeds, "specimen seeds of the diagnosis's simulations")->capture_default_str();
  app.add_option("--plant-seeds", plant_seeds, "specimen seeds of the concealed recordings")->capture_default_str();
  ConcealmentNoise noise;
  add_noise_options(app, noise);
  app.add_option("--work", work, "output folder (per case: recordings, truth.json, diagnosis.json)")->capture_default_str();
  app.add_option("--report", report, "Markdown section to write (for make-report --section)");
  DiagnosisSettings diagnosis;
  add_refit_options(app, diagnosis);
  bool plants_only = false;
  app.add_flag("--plants-only", plants_only,
               "make the concealed recordings and judge each plant without a diagnosis: hidden from B, psi and phi, "
               "and detectable (its true model beats the unchanged one by the ranking's evidence on --seeds and "
               "--held-out-seeds); for choosing a case's magnitude. Writes <work>/plants.json; exit 2 where a plant "
               "is not both");
  CLI11_PARSE(app, argc, argv);
  try {
    const Study study = study_options.load();
    std::ifstream cin_(cases_file);
    if (!cin_) throw ConfigError(cases_file + ": cannot open");
    const nlohmann::json spec = nlohmann::json::parse(cin_);
    BenchmarkSettings s;
    s.diagnosis = diagnosis;
    s.work = work;
    s.cache = std::filesystem::path(work) / "cache";
    s.specimen_model = model;
    s.base = model_variant(study, model);
    for (const auto& c : spec.at("cases"))
      s.cases.push_back({c.at("name"), c.value("mechanism", ""), c.value("parameters", nlohmann::json::object()),
                         c.value("model", "")});
    s.diagnosis.steps = spec.value("steps", nlohmann::json::object());
    if (spec.contains("mechanisms")) s.diagnosis.mechanisms = spec.at("mechanisms").get<std::vector<std::string>>();
    s.diagnosis.seeds = seeds;
    s.noise = noise;
    s.noise.seeds = plant_seeds;
    s.tests.push_back({TestKind::compression, 0, 0});
    if (tests == "all")
      for (double load : study.shear.normal_loads) s.tests.push_back({TestKind::shear, load, 0});
    else if (tests != "compression")
      throw ConfigError("--tests: expected compression or all, got '" + tests + "'");
    const auto publish = [&](const auto& r, const char* json_name) {
      const std::string md = r.markdown();
      std::fputs(md.c_str(), stdout);
      write_atomically(std::filesystem::path(work) / json_name, [&](const std::filesystem::path& tmp) {
        std::ofstream(tmp) << r.to_json().dump(2) << "\n";
      });
      if (!report.empty())
        write_atomically(report, [&](const std::filesystem::path& tmp) { std::ofstream(tmp) << md; });
    };
    if (plants_only) {
      const PlantsResult r = judge_plants(study, s);
      publish(r, "plants.json");
      return r.all_fit() ? 0 : 2;
    }
    const BenchmarkResult r = blind_benchmark(study, s);
    publish(r, "benchmark.json");
    return r.all_pass() ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "blind-benchmark: error: %s\n", e.what());
    return 1;
  }
}
