#pragma once
// The benchmark packing handed to YADE and LIGGGHTS, and their timings read back. Each engine gets the
// same clumps (member centres and radii), box walls, materials, time step, gravity and step count.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "ballast/dem/simulation.h"
#include "peer_process.h"

namespace ballast::dem::bench {

struct OtherRun {
  double seconds = 0;  // wall time of the timed steps
  std::uint64_t steps = 0;
  std::size_t spheres = 0;
  std::string note;
};

struct BenchSetup {
  std::filesystem::path work;  // inputs and logs go here
  std::uint64_t steps = 0, warmup = 0;
  int threads = 1;
};

// Runs `yade -j<threads>` on bench/solver/yade_bench.py; nullopt (with the reason on stderr) if YADE
// is not installed or its run fails.
std::optional<OtherRun> run_yade(const Simulation& packing, const BenchSetup& setup,
                                 const std::filesystem::path& script);

// A peer kept running on the same packing and timed a chunk of steps / chunks steps at a time, each
// when next() asks for it: dem-bench --paired runs ours between the chunks.
class ChunkedPeer {
 public:
  // nullptr (with the reason on stderr) if the peer is not installed; throws if it fails to start.
  static std::unique_ptr<ChunkedPeer> yade(const Simulation& packing, const BenchSetup& setup,
                                           const std::filesystem::path& script, int chunks);
  static std::unique_ptr<ChunkedPeer> liggghts(const Simulation& packing, const BenchSetup& setup, int chunks);
  const std::string& name() const { return name_; }
  OtherRun next();

 private:
  using Reader = OtherRun (*)(const std::string& line);
  ChunkedPeer(std::string name, const std::vector<std::string>& argv, const std::filesystem::path& log,
              std::string chunk_command, std::string marker, Reader read)
      : name_(std::move(name)), process_(argv, log), chunk_command_(std::move(chunk_command)),
        marker_(std::move(marker)), read_(read) {}
  std::string name_;
  PeerProcess process_;
  std::string chunk_command_, marker_;  // what asks for a chunk, and how its answer's line starts
  Reader read_;
};

// Runs LIGGGHTS 3.8 under `mpirun -np <threads>` with the clumps as rigid bodies (fix rigid over
// molecules); nullopt if LIGGGHTS or MPI is missing or the run fails.
std::optional<OtherRun> run_liggghts(const Simulation& packing, const BenchSetup& setup);

}  // namespace ballast::dem::bench
