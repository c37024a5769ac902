#include "ballast/analysis/diagnosis/blind_benchmark.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "ballast/atomic_file.h"
#include "on_threads.h"

namespace ballast::analysis::diagnosis {
namespace {

// The model a case is planted on and diagnosed from.
dem::ModelVariant base_of(const Study& study, const BenchmarkSettings& settings, const ConcealedCase& c) {
  if (c.model.empty()) return settings.base;
  try {
    return model_variant(study, c.model);
  } catch (const ConfigError& e) {
    throw ConfigError("concealed case '" + c.name + "': " + e.what());
  }
}

dem::ModelVariant planted_on(dem::ModelVariant base, const ConcealedCase& c) {
  if (!c.mechanism.empty()) dem::apply_mechanisms(base, {{c.mechanism, c.parameters}}, "concealed case '" + c.name + "'");
  return base;
}

std::string specimen_model_of(const BenchmarkSettings& settings, const ConcealedCase& c) {
  return c.model.empty() ? settings.specimen_model : c.model;
}

// What a case planted, as the JSON outputs name it.
nlohmann::json case_json(const ConcealedCase& c) {
  return {{"case", c.name}, {"planted", c.mechanism}, {"model", c.model}, {"parameters", c.parameters}};
}

// The scorer's look at a planted case's recordings: against its unplanted twin, and its truth.
PlantJudgement judge_plant(const Study& study, const BenchmarkSettings& settings, const ConcealedCase& c,
                           VariantRunner& runner, const std::vector<Recording>& recordings) {
  const std::filesystem::path dir = settings.work / c.name;
  const dem::ModelVariant base = base_of(study, settings, c);
  return {c,
          summary_check(recordings, read_recordings(dir / "unplanted" / "recordings"), feature_settings(study)),
          check_truth(runner, base, planted_on(base, c), recordings, settings.diagnosis)};
}

}  // namespace

// Recordings whose plants run the same simulations (the frame's compliance is added after the run;
// a planted case's twin is the null case of its model) are made by one generator in turn, so that
// the later ones read the first one's runs instead of running them again beside it.
void make_every_concealed(const Study& study, const BenchmarkSettings& settings) {
  struct Concealment {
    ConcealedCase c;
    std::filesystem::path dir;  // recordings/ and truth.json
  };
  struct Group {
    std::string specimen_model;
    std::string runs;  // the plant as the runs see it
    std::vector<Concealment> members;
  };
  std::vector<Group> groups;
  const auto add = [&](const ConcealedCase& c, const std::filesystem::path& dir) {
    const std::string specimen_model = specimen_model_of(settings, c);
    dem::ModelVariant variant = planted_on(base_of(study, settings, c), c);
    variant.frame_compliance = 0;
    const std::string runs = variant.to_json().dump();
    auto at = std::find_if(groups.begin(), groups.end(),
                           [&](const Group& g) { return g.specimen_model == specimen_model && g.runs == runs; });
    if (at == groups.end()) at = groups.insert(groups.end(), Group{specimen_model, runs, {}});
    at->members.push_back({c, dir});
  };
  for (const ConcealedCase& c : settings.cases) {
    add(c, settings.work / c.name);
    if (!c.mechanism.empty())
      add({c.name + " without its mechanism", "", nlohmann::json::object(), c.model}, settings.work / c.name / "unplanted");
  }
  std::cerr << "blind-benchmark: concealed recordings of " << settings.cases.size() << " cases, " << groups.size()
            << " generators side by side\n";
  on_threads(groups.size(), [&](std::size_t g) {
    VariantRunner generator(study, groups[g].specimen_model, settings.cache);
    for (const Concealment& m : groups[g].members) {
      try {
        make_concealed(generator, base_of(study, settings, m.c), m.c, settings.noise, settings.tests,
                       m.dir / "recordings", m.dir / "truth.json");
      } catch (const SimulationFailed& e) {
        throw SimulationFailed("concealed case '" + m.c.name + "': its recordings cannot be made: " + e.what());
      }
    }
  });
}

dem::ModelVariant model_variant(const Study& study, const std::string& model) {
  const auto found = study.models.find(model);
  if (found == study.models.end()) throw ConfigError(study.file.string() + ": /models/" + model + ": no such model");
  dem::ModelVariant v;
  v.ballast = study.material(found->second.material);
  v.law = found->second.law;
  return v;
}

bool BenchmarkResult::all_pass() const {
  for (const auto& c : cases)
    if (!c.score.pass) return false;
  return !cases.empty();
}

std::string BenchmarkResult::markdown() const {
  std::ostringstream md;
  md << std::setprecision(3);
  md << "## Blind benchmark of the discrepancy diagnosis\n\n"
     << "Eq. 1 reduction: of the total (all curves); above the floor: of the part above the Eq. 1 error the true "
        "model leaves against the same recordings (their noise, jitter and chaos), curve by curve, which decides the "
        "pass: on each curve, what the unchanged model leaves above the true model's error is reducible, and what the "
        "refit still leaves above it, on any curve, counts against it.\n\n"
     << "Held out: whether the refit's finding held on specimens the refit did not see (- where none were "
        "held out or the refit's seeds gave no finding).\n\n"
     << "Hidden: whether the planted recordings' B, psi and phi lie inside the range of the same programme's "
        "repeats without the mechanism (the paper's summary checks, item 6 of issue 11).\n\n"
     << "Concealed recordings: specimens of seeds";
  for (std::uint64_t seed : noise.seeds) md << " " << seed;
  md << "; noise seed " << noise.noise_seed << ": force noise " << 100 * noise.force_noise
     << " % of the top level, path noise " << noise.path_noise * 1e6 << " um (standard deviations), levels by "
     << 100 * noise.level_jitter << " % (standard deviation), holds by up to +-" << 100 * noise.hold_jitter
     << " %. Every case's were made first, side by side, in " << generation_seconds
     << " s; a case's wall time is that of its diagnosis, floor and truth check.\n\n"
     << "Truth detectable: whether the planted variant itself beats the unchanged model by the ranking's evidence "
        "on the refit's seeds and on the held-out ones, as a finding must (the scorer's check; where it does not, "
        "the plant is below what the box and the seeds detect).\n\n"
     << "| case | planted | hidden | truth detectable | diagnosis ranks first | finding | held out | main parameter error | Eq. 1 reduction | above the floor | pass | wall s |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cases) {
    md << "| " << c.planted.name << " | " << (c.planted.mechanism.empty() ? "nothing" : c.planted.mechanism)
       << (c.planted.model.empty() ? "" : " on " + c.planted.model) << " | "
       << (!c.summary || c.summary->metrics.empty() ? "-" : c.summary->hidden() ? "yes" : "**no**") << " | "
       << (!c.truth ? "-" : c.truth->detectable() ? "yes" : "**no**") << " | "
       << (c.diagnosis.ranking.candidates.empty() ? "-" : c.diagnosis.ranking.candidates.front().mechanism) << " | "
       << (c.diagnosis.ranking.finding ? "yes" : "no") << " | "
       << (!c.diagnosis.held_out ? "-" : c.diagnosis.held_out->confirmed ? "confirmed" : "refuted") << " | ";
    if (c.score.parameter_error) md << 100 * *c.score.parameter_error << " %";
    else md << "-";
    md << " | ";
    if (c.score.error_reduction) md << 100 * *c.score.error_reduction << " %";
    else md << "-";
    md << " | ";
    if (c.score.reducible_reduction) md << 100 * *c.score.reducible_reduction << " %";
    else md << "-";
    md << " | " << (c.score.pass ? "yes" : "**no**") << " | " << c.wall_seconds << " |\n";
  }
  md << "\n";
  for (const auto& c : cases) {
    md << "### " << c.planted.name << "\n\n" << c.score.summary << ".";
    if (c.summary) md << " The plant is " << c.summary->words() << ".";
    if (c.truth) md << " " << c.truth->words() << ".";
    md << "\n\n" << c.diagnosis.lead() << "\n";
  }
  return md.str();
}

nlohmann::json BenchmarkResult::to_json() const {
  nlohmann::json j = {{"all_pass", all_pass()},
                      {"noise",
                       {{"seeds", noise.seeds},
                        {"noise_seed", noise.noise_seed},
                        {"force_noise", noise.force_noise},
                        {"path_noise", noise.path_noise},
                        {"level_jitter", noise.level_jitter},
                        {"hold_jitter", noise.hold_jitter}}},
                      {"generation_seconds", generation_seconds},
                      {"cases", nlohmann::json::array()}};
  for (const auto& c : cases) {
    nlohmann::json one = case_json(c.planted);
    one.update({{"score", c.score.to_json()},
                {"summary_check", c.summary ? c.summary->to_json() : nlohmann::json(nullptr)},
                {"floor", c.floor ? c.floor->to_json() : nlohmann::json(nullptr)},
                {"truth_check", c.truth ? c.truth->to_json() : nlohmann::json(nullptr)},
                {"diagnosis", c.diagnosis.to_json()},
                {"wall_seconds", c.wall_seconds}});
    j["cases"].push_back(std::move(one));
  }
  return j;
}

BenchmarkResult blind_benchmark(const Study& study, const BenchmarkSettings& settings) {
  // Every case's plant and every candidate is checked before the first simulation, so that a typo in
  // the last case does not cost the runs of the others.
  for (const ConcealedCase& c : settings.cases) planted_on(base_of(study, settings, c), c);
  for (const std::string& name : settings.diagnosis.mechanisms) dem::find_mechanism(name);
  BenchmarkResult out;
  out.noise = settings.noise;
  {
    const auto started = std::chrono::steady_clock::now();
    make_every_concealed(study, settings);
    out.generation_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
  const auto minutes_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count() / 60;
  };
  const auto cases_started = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < settings.cases.size(); ++k) {
    const ConcealedCase& c = settings.cases[k];
    std::cerr << "blind-benchmark: case " << k + 1 << " of " << settings.cases.size() << ", '" << c.name << "'"
              << std::fixed << std::setprecision(1) << " (" << out.generation_seconds / 60 + minutes_since(cases_started)
              << " min so far";
    // The cases differ several times over in cost (the null case refits most), so this is rough.
    if (k > 0)
      std::cerr << "; about " << minutes_since(cases_started) / static_cast<double>(k) * static_cast<double>(settings.cases.size() - k)
                << " min more at the pace of the cases so far";
    std::cerr << ")\n" << std::defaultfloat;
    const auto started = std::chrono::steady_clock::now();
    const std::filesystem::path dir = settings.work / c.name;
    const dem::ModelVariant base = base_of(study, settings, c);
    VariantRunner runner(study, specimen_model_of(settings, c), settings.cache);
    const std::vector<Recording> recordings = read_recordings(dir / "recordings");
    const Diagnosis d = diagnose(runner, base, recordings, settings.diagnosis);
    write_atomically(dir / "diagnosis.json", [&](const std::filesystem::path& tmp) {
      std::ofstream(tmp) << d.to_json().dump(2) << "\n";
    });
    std::ifstream truth_in(dir / "truth.json");
    const nlohmann::json truth = nlohmann::json::parse(truth_in);
    std::optional<CurveErrors> floor;
    std::optional<SummaryCheck> summary;
    std::optional<TruthCheck> truth_check;
    if (!c.mechanism.empty()) {
      PlantJudgement plant = judge_plant(study, settings, c, runner, recordings);
      summary = std::move(plant.summary);
      truth_check = std::move(plant.truth);
      // The floor: the true model on the seeds of the diagnosis's Eq. 1 (the scorer knows the truth; the
      // diagnosis did not).
      floor = curve_errors(recordings, runner.run_all(planted_on(base, c), settings.tests, d.eq1_seeds));
    }
    BenchmarkCaseResult r{c, d, score(d, truth, floor), summary, floor, truth_check, 0};
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    out.cases.push_back(std::move(r));
  }
  return out;
}

PlantsResult judge_plants(const Study& study, const BenchmarkSettings& settings) {
  make_every_concealed(study, settings);
  PlantsResult out;
  out.seeds = settings.diagnosis.seeds;
  out.held_out_seeds = settings.diagnosis.held_out_seeds;
  for (const ConcealedCase& c : settings.cases) {
    if (c.mechanism.empty()) continue;
    std::cerr << "blind-benchmark: judging the plant of '" << c.name << "'\n";
    VariantRunner runner(study, specimen_model_of(settings, c), settings.cache);
    out.cases.push_back(judge_plant(study, settings, c, runner, read_recordings(settings.work / c.name / "recordings")));
  }
  return out;
}

bool PlantsResult::all_fit() const {
  return !cases.empty() && std::all_of(cases.begin(), cases.end(), [](const PlantJudgement& p) { return p.fit(); });
}

std::string PlantsResult::markdown() const {
  std::ostringstream md;
  md << std::setprecision(3);
  const auto list = [&](const std::vector<std::uint64_t>& v) {
    for (std::size_t k = 0; k < v.size(); ++k) md << (k ? " " : "") << v[k];
  };
  md << "## The plants judged, without a diagnosis\n\n"
     << "Hidden: B, psi and phi of the planted recordings inside the range of its unplanted twin's. Detectable: "
        "the true model beats the unchanged one by the ranking's evidence on seeds ";
  list(seeds);
  if (!held_out_seeds.empty()) {
    md << " and again on seeds ";
    list(held_out_seeds);
  }
  md << ". A case fit for the benchmark is both.\n\n"
     << "| case | planted | hidden | gain on the first seeds | gain held out | detectable | fit |\n"
     << "|---|---|---|---:|---:|---|---|\n";
  for (const PlantJudgement& p : cases) {
    md << "| " << p.planted.name << " | " << p.planted.mechanism << " " << p.planted.parameters.dump() << " | "
       << (p.summary.hidden() ? "yes" : "no") << " | " << p.truth.refit_seeds.gain << " | ";
    if (p.truth.held_out) md << p.truth.held_out->gain;
    else md << "-";
    md << " | " << (p.truth.detectable() ? "yes" : "no") << " | " << (p.fit() ? "yes" : "**no**") << " |\n";
  }
  md << "\n";
  for (const PlantJudgement& p : cases)
    md << "- " << p.planted.name << ": " << p.summary.words() << ". " << p.truth.words() << ".\n";
  return md.str();
}

nlohmann::json PlantsResult::to_json() const {
  nlohmann::json j = {{"all_fit", all_fit()}, {"seeds", seeds}, {"held_out_seeds", held_out_seeds},
                      {"cases", nlohmann::json::array()}};
  for (const PlantJudgement& p : cases) {
    nlohmann::json one = case_json(p.planted);
    one.update({{"summary_check", p.summary.to_json()}, {"truth_check", p.truth.to_json()}, {"fit", p.fit()}});
    j["cases"].push_back(std::move(one));
  }
  return j;
}

}  // namespace ballast::analysis::diagnosis
