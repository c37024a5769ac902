#include "other_engines.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ballast::dem::bench {
namespace {

bool installed(const char* program) {
  return std::system((std::string("command -v ") + program + " > /dev/null 2>&1").c_str()) == 0;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const Material& ballast_of(const Simulation& s) { return s.materials()[s.spheres().material.front()]; }
const Material& steel_of(const Simulation& s) { return s.materials()[s.walls().front().material]; }

// The box the walls make: [0, length] x [0, width] with the floor at z = 0.
Vec3 box_of(const Simulation& s) {
  Vec3 hi = Vec3::Zero();
  for (const Wall& w : s.walls()) hi = hi.cwiseMax(w.centre);
  return hi;
}

nlohmann::json material_json(const Material& m) {
  return {{"young", m.young}, {"poisson", m.poisson}, {"density", m.density}, {"friction", m.friction}};
}

// yade_bench.py's input: the packing, the step, the steps to time and, for chunks > 0, their chunks.
std::filesystem::path write_yade_input(const Simulation& sim, const BenchSetup& setup, int chunks) {
  nlohmann::json j;
  j["ballast"] = material_json(ballast_of(sim));
  j["steel"] = material_json(steel_of(sim));
  const Vec3 box = box_of(sim);
  j["box"] = {box.x(), box.y()};
  j["dt"] = sim.time_step();
  j["steps"] = setup.steps;
  j["warmup"] = setup.warmup;
  j["gravity"] = {0.0, 0.0, -9.81};
  const Clumps& c = sim.clumps();
  const Spheres& s = sim.spheres();
  for (std::size_t k = 0; k < c.size(); ++k) {
    nlohmann::json members = nlohmann::json::array();
    for (std::uint32_t m = c.first_sphere[k]; m < c.first_sphere[k] + c.sphere_count[k]; ++m)
      members.push_back({s.position[m].x(), s.position[m].y(), s.position[m].z(), s.radius[m]});
    j["clumps"].push_back(members);
    j["velocity"].push_back({c.velocity[k].x(), c.velocity[k].y(), c.velocity[k].z()});
    j["angular_momentum"].push_back({c.angular_momentum[k].x(), c.angular_momentum[k].y(), c.angular_momentum[k].z()});
  }
  j["chunks"] = chunks;
  const auto input = setup.work / "yade_packing.json";
  std::ofstream(input) << std::setprecision(17) << j.dump();
  return input;
}

bool yade_installed() {
  if (installed("yade")) return true;
  std::fprintf(stderr, "dem-bench: yade not installed, skipped\n");
  return false;
}

std::vector<std::string> yade_command(const BenchSetup& setup, const std::filesystem::path& script,
                                      const std::filesystem::path& input) {
  return {"yade", "-j" + std::to_string(setup.threads), "-n", "-x", script.string(), input.string()};
}

bool liggghts_installed() {
  if (installed("liggghts") && installed("mpirun")) return true;
  std::fprintf(stderr, "dem-bench: liggghts or mpirun not installed, skipped\n");
  return false;
}

// The packing as LIGGGHTS data and an input that sets it up, without a run.
std::filesystem::path write_liggghts_input(const Simulation& sim, const BenchSetup& setup) {
  const Spheres& s = sim.spheres();
  const Material& b = ballast_of(sim);
  const Material& w = steel_of(sim);
  const Vec3 box = box_of(sim);
  double top = 0;
  for (const Vec3& x : s.position) top = std::max(top, x.z());
  const auto data = setup.work / "liggghts.data", input = setup.work / "liggghts.in";
  {
    std::ofstream d(data);
    d << std::setprecision(17) << "dem-bench packing\n\n" << s.size() << " atoms\n2 atom types\n\n"
      << "0 " << box.x() << " xlo xhi\n0 " << box.y() << " ylo yhi\n0 " << top + 0.05 << " zlo zhi\n\nAtoms\n\n";
    for (std::size_t k = 0; k < s.size(); ++k)  // id type x y z diameter density molecule
      d << k + 1 << " 1 " << s.position[k].x() << ' ' << s.position[k].y() << ' ' << s.position[k].z() << ' '
        << 2 * s.radius[k] << ' ' << b.density << ' ' << s.clump[k] + 1 << '\n';
  }
  {
    std::ofstream in(input);
    in << std::setprecision(17)
       << "# dem-bench packing: clumps as rigid bodies (fix rigid over molecules), Hertz with tangential history\n"
       << "atom_style hybrid granular molecular\natom_modify map array\nboundary f f f\nnewton off\n"
       << "communicate single vel yes\nunits si\nhard_particles yes\nread_data " << data.string() << "\n"
       << "neighbor " << sim.skin() << " bin\nneigh_modify delay 0 exclude molecule all\n"
       << "fix m1 all property/global youngsModulus peratomtype " << b.young << ' ' << w.young << "\n"
       << "fix m2 all property/global poissonsRatio peratomtype " << b.poisson << ' ' << w.poisson << "\n"
       << "fix m3 all property/global coefficientRestitution peratomtypepair 2 1 1 1 1\n"
       << "fix m4 all property/global coefficientFriction peratomtypepair 2 " << b.friction << ' '
       << std::min(b.friction, w.friction) << ' ' << std::min(b.friction, w.friction) << ' ' << w.friction << "\n"
       << "pair_style gran model hertz tangential history\npair_coeff * *\n"
       << "timestep " << sim.time_step() << "\n"
       << "fix wz all wall/gran model hertz tangential history primitive type 2 zplane 0.0\n"
       << "fix wx0 all wall/gran model hertz tangential history primitive type 2 xplane 0.0\n"
       << "fix wx1 all wall/gran model hertz tangential history primitive type 2 xplane " << box.x() << "\n"
       << "fix wy0 all wall/gran model hertz tangential history primitive type 2 yplane 0.0\n"
       << "fix wy1 all wall/gran model hertz tangential history primitive type 2 yplane " << box.y() << "\n"
       << "fix gravity all gravity 9.81 vector 0.0 0.0 -1.0\n"
       << "fix clumps all rigid molecule\n"
       << "thermo 1000\n";
  }
  return input;
}

std::vector<std::string> liggghts_command(const BenchSetup& setup) {
  return {"mpirun", "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(setup.threads),
          "liggghts", "-echo", "none", "-log", "none"};
}

const std::regex& liggghts_loop_line() {
  static const std::regex loop(R"(Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms)");
  return loop;
}

OtherRun liggghts_loop(const std::smatch& m) {
  return OtherRun{std::stod(m[1]), std::stoull(m[3]), std::stoull(m[4]), "fix rigid, MPI ranks"};
}

// "YADE_RESULT ..." or "YADE_CHUNK ...": steps, seconds, spheres, contacts.
OtherRun read_yade_line(const std::string& line) {
  std::istringstream in(line);
  std::string marker;
  OtherRun r;
  std::size_t contacts = 0;
  in >> marker >> r.steps >> r.seconds >> r.spheres >> contacts;
  if (!in) throw std::runtime_error("dem-bench: cannot read YADE's line '" + line + "'");
  r.note = std::to_string(contacts) + " contacts";
  return r;
}

OtherRun read_liggghts_chunk(const std::string& line) {
  std::smatch m;
  if (!std::regex_search(line, m, liggghts_loop_line()))
    throw std::runtime_error("dem-bench: cannot read LIGGGHTS's line '" + line + "'");
  return liggghts_loop(m);
}

}  // namespace

std::optional<OtherRun> run_yade(const Simulation& sim, const BenchSetup& setup, const std::filesystem::path& script) {
  if (!yade_installed()) return std::nullopt;
  const auto input = write_yade_input(sim, setup, 0), log = setup.work / "yade.log";
  std::string command;
  for (const std::string& a : yade_command(setup, script, input)) command += a + " ";
  command += "> " + log.string() + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "dem-bench: yade failed, see %s\n", log.c_str());
    return std::nullopt;
  }
  std::istringstream text(slurp(log));
  for (std::string line; std::getline(text, line);)
    if (line.rfind("YADE_RESULT ", 0) == 0) return read_yade_line(line);
  std::fprintf(stderr, "dem-bench: no YADE_RESULT in %s\n", log.c_str());
  return std::nullopt;
}

std::unique_ptr<ChunkedPeer> ChunkedPeer::yade(const Simulation& sim, const BenchSetup& setup,
                                               const std::filesystem::path& script, int chunks) {
  if (!yade_installed()) return nullptr;
  const auto input = write_yade_input(sim, setup, chunks);
  std::unique_ptr<ChunkedPeer> y(new ChunkedPeer("YADE 2023.02a", yade_command(setup, script, input),
                                                 setup.work / "yade-paired.log", "run", "YADE_CHUNK", read_yade_line));
  y->process_.await("YADE_READY");
  y->process_.pause();
  return y;
}

std::unique_ptr<ChunkedPeer> ChunkedPeer::liggghts(const Simulation& sim, const BenchSetup& setup, int chunks) {
  if (!liggghts_installed()) return nullptr;
  const auto input = write_liggghts_input(sim, setup);
  // "pre no post no": each chunk goes on from the last without a new set-up, as one long run would.
  const std::string chunk = "run " + std::to_string(setup.steps / static_cast<std::uint64_t>(chunks)) + " pre no post no";
  std::unique_ptr<ChunkedPeer> l(new ChunkedPeer("LIGGGHTS 3.8", liggghts_command(setup),
                                                 setup.work / "liggghts-paired.log", chunk, "Loop time of",
                                                 read_liggghts_chunk));
  l->process_.send("include " + input.string());
  l->process_.send("run " + std::to_string(setup.warmup));
  l->process_.await("Loop time of");
  l->process_.pause();
  return l;
}

OtherRun ChunkedPeer::next() {
  process_.resume();
  process_.send(chunk_command_);
  const OtherRun r = read_(process_.await(marker_));
  process_.pause();
  return r;
}

std::optional<OtherRun> run_liggghts(const Simulation& sim, const BenchSetup& setup) {
  if (!liggghts_installed()) return std::nullopt;
  const auto input = write_liggghts_input(sim, setup), runs = setup.work / "liggghts-runs.in",
             log = setup.work / "liggghts.log";
  std::ofstream(runs) << "include " << input.string() << "\nrun " << setup.warmup << "\nrun " << setup.steps << "\n";
  std::string command;
  for (const std::string& a : liggghts_command(setup)) command += a + " ";
  command += "-in " + runs.string() + " > " + log.string() + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "dem-bench: liggghts failed, see %s\n", log.c_str());
    return std::nullopt;
  }
  // The second "Loop time" is the timed run.
  const std::string text = slurp(log);
  std::optional<OtherRun> last;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), liggghts_loop_line()); it != std::sregex_iterator(); ++it)
    last = liggghts_loop(*it);
  if (!last || last->steps != setup.steps) {
    std::fprintf(stderr, "dem-bench: no timed run in %s\n", log.c_str());
    return std::nullopt;
  }
  return last;
}

}  // namespace ballast::dem::bench
