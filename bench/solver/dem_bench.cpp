// dem-bench: sphere-steps per second of the engine on the paper's dense packing (3317 clumps of three
// spheres in the 300 x 300 mm box), Hertz-Mindlin at a fixed time step, on 1 and 2 threads; with
// --yade and --liggghts the same packing and step run in YADE 2023.02a and LIGGGHTS 3.8, and the
// table gives every speed beside ours with the ratio. With --rounds N the whole set runs N times,
// engine after engine, and each ratio to a peer is the median of the N rounds' ratios: this
// machine's speed drifts by up to two times within minutes, and a peer's run lasts ten times ours.
// --packing times another snapshot instead, such as a specimen at rest (specimen_at_rest.sh).
// --paired N keeps the peers running and times their steps in N chunks, each right after a run of
// ours, so that each ratio compares two timings a second or two apart.
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ballast/analysis/statistics.h"
#include "engine_timing.h"
#include "other_engines.h"
#include "packing.h"

namespace {

using namespace ballast::dem;
using namespace ballast::dem::bench;

struct Row {
  std::string engine;
  int threads;
  std::uint64_t steps;
  std::size_t spheres;
  Timing time;
  std::string note;
  double rate() const { return static_cast<double>(steps) * static_cast<double>(spheres) / time.wall; }
};

// FNV-1a over the bits of every sphere's position and velocity: two builds that print the same
// value ended the run in the same state, to the bit.
std::uint64_t state_hash(const Simulation& sim) {
  std::uint64_t h = 14695981039346656037ull;
  const auto mix = [&](const Vec3& v) {
    for (int a = 0; a < 3; ++a) {
      std::uint64_t bits;
      std::memcpy(&bits, &v[a], sizeof bits);
      for (int b = 0; b < 8; ++b) h = (h ^ ((bits >> (8 * b)) & 0xff)) * 1099511628211ull;
    }
  };
  for (std::size_t k = 0; k < sim.spheres().size(); ++k) {
    mix(sim.spheres().position[k]);
    mix(sim.spheres().velocity[k]);
  }
  return h;
}

// Our engine on the packing: `repeats` runs of `steps` steps, each from the snapshot after 200
// untimed steps, timed together. A run of 3000 steps lasts about a second and a peer's ten or
// twenty, and this machine's speed changes within seconds: repeats let our sample span as long.
Row time_ours(const std::filesystem::path& packing_file, const std::string& law, const ballast::Study& study,
              int threads, std::uint64_t steps, int repeats, double skin, const std::string& split) {
  omp_set_num_threads(threads);
  parallel_thresholds().balance_by_cost = split != "count";
  parallel_thresholds().balance_by_clock = split == "timed";
  Row r{"ballast (" + law + ", split " + split + ")", threads, steps * static_cast<std::uint64_t>(repeats), 0, {}, {}};
  std::uint64_t hash = 0;
  for (int k = 0; k < repeats; ++k) {
    Simulation sim = Simulation::load_snapshot(packing_file, nullptr, law);
    if (law == "cdm") {  // the ballast gets Calcite's CDM parameters under the packing's name for it
      const std::uint32_t ballast = sim.spheres().material.front();
      ballast::Material m = study.material("calcite");
      m.name = sim.materials()[ballast].name;
      sim.set_material(ballast, m);
    }
    sim.set_gravity(Vec3(0, 0, -9.81));
    sim.set_numerical_damping(0.0);
    if (skin > 0) sim.set_skin(skin);
    sim.run(200);  // warm caches and lists
    const std::uint64_t builds = sim.list_builds();
    const Timing t = timed([&] { sim.run(steps); });
    r.time.wall += t.wall;
    r.time.cpu += t.cpu;
    const std::uint64_t ended = state_hash(sim);
    if (k > 0 && ended != hash)
      throw std::runtime_error("repeat " + std::to_string(k + 1) + " of " + law + " on " + std::to_string(threads) +
                               " threads ended in another state than the first");
    hash = ended;
    r.spheres = sim.spheres().size();
    const ContactStatistics st = sim.contact_statistics();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    r.note = std::to_string(st.contacts) + " contacts, " +
             std::to_string(sim.sphere_pairs().size() + sim.wall_pairs().size()) + " listed pairs, " +
             std::to_string(sim.list_builds() - builds) + " list builds, state " + hex;
  }
  if (repeats > 1) r.note = std::to_string(repeats) + " runs of " + std::to_string(steps) + " steps, each " + r.note;
  return r;
}

// Row k of the round whose row k has the median speed (the lower of the middle two).
std::vector<Row> median_rows(const std::vector<std::vector<Row>>& rounds) {
  std::vector<Row> rows;
  for (std::size_t k = 0; k < rounds.front().size(); ++k) {
    std::vector<const Row*> kth;
    for (const auto& round : rounds) kth.push_back(&round[k]);
    std::sort(kth.begin(), kth.end(), [](const Row* a, const Row* b) { return a->rate() < b->rate(); });
    rows.push_back(*kth[(kth.size() - 1) / 2]);
  }
  return rows;
}

// For every peer row: our first row of the same thread count over it, round by round, and the median.
void print_peer_ratios(const std::vector<std::vector<Row>>& rounds, std::size_t ours) {
  const std::vector<Row>& first = rounds.front();
  for (std::size_t k = ours; k < first.size(); ++k) {
    const auto mine = std::find_if(first.begin(), first.begin() + static_cast<std::ptrdiff_t>(ours),
                                   [&](const Row& r) { return r.threads == first[k].threads; });
    if (mine == first.begin() + static_cast<std::ptrdiff_t>(ours)) continue;
    const auto m = static_cast<std::size_t>(mine - first.begin());
    std::vector<double> ratios;
    std::string each;
    for (const auto& round : rounds) {
      ratios.push_back(round[m].rate() / round[k].rate());
      char text[32];
      std::snprintf(text, sizeof text, "%s%.1f", each.empty() ? "" : ", ", ratios.back());
      each += text;
    }
    std::printf("%s / %s on %d threads: %.1f times (median of %zu rounds: %s)\n", mine->engine.c_str(),
                first[k].engine.c_str(), first[k].threads, ballast::analysis::median(ratios), rounds.size(),
                each.c_str());
  }
}

struct Interval {
  double low = 0, high = 0;
};

// 95 % percentile bootstrap of the mean, with a fixed seed so that a rerun prints the same interval.
Interval bootstrap_mean(const std::vector<double>& values) {
  std::mt19937_64 random(12345);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::vector<double> means(10000);
  for (double& m : means) {
    double sum = 0;
    for (std::size_t k = 0; k < values.size(); ++k) sum += values[pick(random)];
    m = sum / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  return {means[means.size() / 40], means[means.size() - 1 - means.size() / 40]};
}

struct PairedSetup {
  std::filesystem::path packing_file, yade_script, work;
  bool yade = false, liggghts = false;
  std::uint64_t steps = 0;
  int repeats = 1, rounds = 1, chunks = 0;
  double skin = 0;
  std::string split;
};

// One peer's side of the pairs: its speed in each chunk and ours in the run just before it.
struct PairedPeer {
  std::string name, note;
  double target = 0;  // the ratio the issue asks for (20 times YADE); 0: none
  std::vector<double> ours, peer, ratios;
};

void print_pairs(const PairedPeer& p, const std::string& our_note, const PairedSetup& setup) {
  double mean = 0;
  for (double r : p.ratios) mean += r / static_cast<double>(p.ratios.size());
  const Interval ci = bootstrap_mean(p.ratios);
  const auto [low, high] = std::minmax_element(p.ratios.begin(), p.ratios.end());
  std::printf("\nours / %s, %zu pairs (%d rounds of %d chunks of %llu steps; ours: %s):\n", p.name.c_str(),
              p.ratios.size(), setup.rounds, setup.chunks,
              static_cast<unsigned long long>(setup.steps / static_cast<std::uint64_t>(setup.chunks)), our_note.c_str());
  std::printf("  ours  median %.3e sphere-steps/s (%.3e-%.3e)\n", ballast::analysis::median(p.ours),
              *std::min_element(p.ours.begin(), p.ours.end()), *std::max_element(p.ours.begin(), p.ours.end()));
  std::printf("  peer  median %.3e sphere-steps/s (%.3e-%.3e; last chunk: %s)\n", ballast::analysis::median(p.peer),
              *std::min_element(p.peer.begin(), p.peer.end()), *std::max_element(p.peer.begin(), p.peer.end()),
              p.note.c_str());
  std::printf("  ratio: mean of the pairs %.1f (bootstrap 95 %%: %.1f-%.1f), median %.1f, range %.1f-%.1f", mean, ci.low,
              ci.high, ballast::analysis::median(p.ratios), *low, *high);
  if (p.target > 0)
    std::printf(", %td of %zu pairs at %g or more",
                std::count_if(p.ratios.begin(), p.ratios.end(), [&](double r) { return r >= p.target; }), p.ratios.size(),
                p.target);
  std::printf("\n");
}

// Each pair: a run of ours (--steps from the packing, --repeat times), then each peer's next chunk
// of steps / chunks steps, new peer processes from the packing each round. Over a round a peer's
// chunks add up to one run of --steps, so the mean of the pairs' ratios estimates the ratio of the
// two whole runs, each pair timed within seconds.
void paired_with_peers(const Simulation& packing, const ballast::Study& study, const std::string& law, int threads,
                       const PairedSetup& p) {
  std::vector<PairedPeer> sides;
  std::string our_note;
  for (int round = 1; round <= p.rounds; ++round) {
    const BenchSetup setup{p.work, p.steps, 200, threads};
    std::vector<std::unique_ptr<ChunkedPeer>> peers;
    std::vector<double> targets;
    const auto add = [&](std::unique_ptr<ChunkedPeer> peer, double target) {
      if (!peer) return;
      peers.push_back(std::move(peer));
      targets.push_back(target);
    };
    if (p.yade) add(ChunkedPeer::yade(packing, setup, p.yade_script, p.chunks), 20);
    if (p.liggghts) add(ChunkedPeer::liggghts(packing, setup, p.chunks), 0);
    if (peers.empty()) return;
    if (sides.empty())
      for (std::size_t e = 0; e < peers.size(); ++e) sides.push_back({peers[e]->name(), {}, targets[e], {}, {}, {}});
    for (int k = 1; k <= p.chunks; ++k) {
      const Row mine = time_ours(p.packing_file, law, study, threads, p.steps, p.repeats, p.skin, p.split);
      our_note = mine.note;
      std::fprintf(stderr, "  round %d, pair %d of %d: ours %.3e", round, k, p.chunks, mine.rate());
      for (std::size_t e = 0; e < peers.size(); ++e) {
        const OtherRun theirs = peers[e]->next();
        PairedPeer& side = sides[e];
        side.ours.push_back(mine.rate());
        side.peer.push_back(static_cast<double>(theirs.steps) * static_cast<double>(theirs.spheres) / theirs.seconds);
        side.ratios.push_back(side.ours.back() / side.peer.back());
        side.note = theirs.note;
        std::fprintf(stderr, ", %s %.3e (%.1f)", side.name.c_str(), side.peer.back(), side.ratios.back());
      }
      std::fprintf(stderr, " sphere-steps/s\n");
    }
  }
  std::printf("\n%s on %d threads:", law.c_str(), threads);
  for (const PairedPeer& side : sides) print_pairs(side, our_note, p);
}

void print(const std::vector<Row>& rows) {
  const double ours = rows.front().rate();
  std::printf("\n%-36s %7s %7s %8s %9s %9s %12s %8s  %s\n", "engine", "threads", "spheres", "steps", "wall [s]",
              "cpu [s]", "sphere-st/s", "vs ours", "notes");
  for (const Row& r : rows)
    std::printf("%-36s %7d %7zu %8llu %9.2f %9.2f %12.3e %8.3f  %s\n", r.engine.c_str(), r.threads, r.spheres,
                static_cast<unsigned long long>(r.steps), r.time.wall, r.time.cpu, r.rate(), r.rate() / ours,
                r.note.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Speed of the DEM engine on the paper's dense packing, beside YADE and LIGGGHTS."};
  std::filesystem::path work = "build/dem-bench", config = std::filesystem::path(BALLAST_SOURCE_DIR) / "config/paper.json";
  std::uint64_t steps = 3000;
  std::vector<int> threads{2, 1};
  std::vector<std::string> laws{"hertz_mindlin"};
  bool yade = false, liggghts = false;
  double skin = 0;
  int rounds = 1, repeats = 1, paired = 0;
  std::vector<std::string> splits{"timed"};
  std::filesystem::path given_packing;
  app.add_option("--work", work, "directory for the packing and the other engines' inputs")->capture_default_str();
  app.add_option("--config", config, "study configuration (clump, box, materials)")->capture_default_str();
  app.add_option("--steps", steps, "timed steps per run")->capture_default_str();
  app.add_option("--threads", threads, "thread counts to time")->delimiter(',')->capture_default_str();
  app.add_option("--laws", laws, "contact laws to time (hertz_mindlin, cdm)")->delimiter(',')->capture_default_str();
  app.add_option("--packing", given_packing,
                 "time this snapshot (a specimen at rest from specimen_at_rest.sh, say) instead of the work "
                 "directory's packing; the peers get its clumps, box, materials and step")
      ->check(CLI::ExistingFile);
  app.add_option("--skin", skin, "Verlet skin of our engine (m); 0: the packing's (0.5 mm)");
  app.add_option("--split", splits,
                 "how threads share the step's loops: timed (the engine's default: the contact pass starts at "
                 "equal estimated cost, then every split follows the threads' times), cost (fixed at equal "
                 "estimated cost), count (fixed at equal counts); several are timed side by side")
      ->delimiter(',')
      ->check(CLI::IsMember({"timed", "cost", "count"}))
      ->capture_default_str();
  app.add_flag("--yade", yade, "also time YADE (yade -j<threads>) on the same packing and step");
  app.add_flag("--liggghts", liggghts, "also time LIGGGHTS (mpirun -np <threads>) on the same packing and step");
  app.add_option("--rounds", rounds,
                 "times the whole set runs, engine after engine; the table shows each row's median round and every "
                 "ratio to a peer is the median of the rounds' ratios")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--repeat", repeats,
                 "runs of our engine, each of --steps from the packing, timed together as one row; with peers, about "
                 "as many as make our row last as long as theirs (10-20)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--paired", paired,
                 "keep the peers (--yade, --liggghts) running and time their --steps in N chunks, each right after a "
                 "run of ours, and print the ratios pair by pair; --rounds then starts the peers again from the packing")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(work);
    const ballast::Study study = ballast::load_study(config);
    // "-x": clumps in order of x (loose_cloud.h); a packing made before in layer order is not reused.
    const auto packing_file = given_packing.empty() ? work / "packing-x.h5" : given_packing;
    {
      const Simulation sim = given_packing.empty() ? packing(study, PackingRecipe{}, packing_file)
                                                   : Simulation::load_snapshot(packing_file);
      // The peers' inputs take the ballast from the first sphere and the steel and box from the walls.
      if (sim.spheres().size() == 0 || sim.walls().empty())
        throw std::runtime_error(packing_file.string() +
                                 ": a packing needs spheres and the walls of its box; this one has " +
                                 std::to_string(sim.spheres().size()) + " spheres and " +
                                 std::to_string(sim.walls().size()) + " walls");
      std::printf("packing %s: %zu clumps, %zu spheres, %zu contacts, dt = %g s (%.2f of the Rayleigh step)\n",
                  packing_file.c_str(), sim.clumps().size(), sim.spheres().size(), sim.contact_statistics().contacts,
                  sim.time_step(), sim.time_step() / sim.stable_time_step().limit);
    }
    const Simulation sim = Simulation::load_snapshot(packing_file);
    const auto yade_script = std::filesystem::path(BALLAST_SOURCE_DIR) / "bench/solver/yade_bench.py";
    if (paired > 0) {
      if (!yade && !liggghts) throw std::runtime_error("--paired times peers: give --yade, --liggghts or both");
      if (steps % static_cast<std::uint64_t>(paired) != 0)
        throw std::runtime_error("--paired " + std::to_string(paired) + " must divide --steps " + std::to_string(steps));
      const PairedSetup p{packing_file, yade_script, work, yade, liggghts, steps, repeats, rounds, paired, skin, splits.front()};
      for (const auto& law : laws)
        for (int t : threads) paired_with_peers(sim, study, law, t, p);
      std::printf("peak memory of this process: %.0f MB\n", peak_memory_mb());
      return 0;
    }
    std::vector<std::vector<Row>> by_round;
    std::size_t ours = 0;
    for (int round = 1; round <= rounds; ++round) {
      std::vector<Row> rows;
      for (const auto& law : laws)
        for (int t : threads)
          for (const auto& split : splits) {
            rows.push_back(time_ours(packing_file, law, study, t, steps, repeats, skin, split));
            std::fprintf(stderr, "  round %d: %s, %d threads, split by %s: %.3e sphere-steps/s\n", round, law.c_str(), t,
                         split.c_str(), rows.back().rate());
          }
      ours = rows.size();
      for (int t : threads) {
        const BenchSetup setup{work, steps, 200, t};
        if (yade)
          if (const auto r = run_yade(sim, setup, yade_script))
            rows.push_back(Row{"YADE 2023.02a", t, r->steps, r->spheres, {r->seconds, 0}, r->note});
        if (liggghts)
          if (const auto r = run_liggghts(sim, setup))
            rows.push_back(Row{"LIGGGHTS 3.8", t, r->steps, r->spheres, {r->seconds, 0}, r->note});
      }
      // A peer that fails in one round but not another leaves rows that no longer line up.
      if (!by_round.empty() && rows.size() != by_round.front().size())
        throw std::runtime_error("round " + std::to_string(round) + " timed " + std::to_string(rows.size()) +
                                 " runs, round 1 " + std::to_string(by_round.front().size()));
      by_round.push_back(std::move(rows));
    }
    if (rounds > 1) std::printf("\neach row: its median round of %d\n", rounds);
    print(median_rows(by_round));
    print_peer_ratios(by_round, ours);
    std::printf("peak memory of this process: %.0f MB\n", peak_memory_mb());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
