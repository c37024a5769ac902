#pragma once
// The DEM engine: rigid clumps of spheres, walls in movable groups, one contact law, leap-frog time
// stepping as YADE's NewtonIntegrator does it. One step:
//   1. rebuild the neighbour lists if something moved more than half the skin;
//   2. contact forces (the law's loop over sphere pairs and sphere-wall pairs, in parallel);
//   3. wall-group totals, then each group's driver (a servo) sets the group's velocity;
//   4. per clump, in parallel: gather member forces in a fixed order, gravity, optional non-viscous
//      damping, v += a dt, x += v dt, L += T dt, free rotation; members follow rigidly;
//   5. wall groups move by their velocity.
// Results do not depend on the number of threads: every sum runs in an order fixed by the lists.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/dem/contact/force_loop.h"
#include "ballast/dem/contact/neighbour_search.h"
#include "ballast/dem/contact/pair_table.h"
#include "ballast/dem/model/clumps.h"
#include "ballast/dem/model/spheres.h"
#include "ballast/dem/model/walls.h"
#include "ballast/dem/share_balance.h"
#include "ballast/dem/time_step.h"

namespace ballast::dem {

struct BodyMotion {
  Vec3 velocity = Vec3::Zero();          // m/s
  Vec3 angular_velocity = Vec3::Zero();  // rad/s, world frame
  bool dynamic = true;                   // false: moves as prescribed, whatever the forces
};

// YADE's definitions (contact-laws.md 2.6): ratios over all existing contacts.
struct ContactStatistics {
  std::size_t contacts = 0;        // sphere-sphere and sphere-wall contacts that exist
  std::size_t sphere_contacts = 0;
  double yielding_ratio = 0;
  double sliding_ratio = 0;
  double mean_normal_force = 0;    // N, over existing contacts
};

class Simulation {
 public:
  // law: a registered law name (law_registry.h); law_options: its options block.
  explicit Simulation(const std::string& law, const nlohmann::json& law_options = nlohmann::json::object());
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  // --- materials ---
  std::uint32_t add_material(const Material& m);
  // Replaces a material; existing contacts take the new constants at once (e.g. settling friction).
  void set_material(std::uint32_t id, const Material& m);
  std::uint32_t material_id(const std::string& name) const;  // throws std::out_of_range
  std::span<const Material> materials() const { return materials_; }

  // --- bodies ---
  std::uint32_t add_sphere(const Vec3& centre, double radius, std::uint32_t material, const BodyMotion& motion = {});
  // Members in world coordinates; mass and inertia from the parallel-axis sum (rigid_shape.h).
  std::uint32_t add_clump(std::span<const Vec3> centres, std::span<const double> radii, std::uint32_t material,
                          const BodyMotion& motion = {});
  void set_velocity(std::uint32_t clump, const Vec3& v);
  // World angular velocity; for a dynamic body this sets its angular momentum.
  void set_angular_velocity(std::uint32_t clump, const Vec3& w);
  void set_dynamic(std::uint32_t clump, bool dynamic);
  const Spheres& spheres() const { return spheres_; }
  const Clumps& clumps() const { return clumps_; }

  // --- walls ---
  std::uint32_t add_wall_group(const std::string& name);
  std::uint32_t wall_group_id(const std::string& name) const;  // throws std::out_of_range
  std::uint32_t add_wall(const Wall& wall);  // wall.group must exist; normal, u, v are normalised
  WallGroup& wall_group(std::uint32_t id) { return groups_.at(id); }
  const WallGroup& wall_group(std::uint32_t id) const { return groups_.at(id); }
  std::span<const WallGroup> wall_groups() const { return groups_; }
  std::span<const Wall> walls() const { return walls_; }
  void set_driver(std::uint32_t group, std::shared_ptr<WallDriver> driver);
  // Lets a group turn on a seat (control/tilt_seat.h). Throws std::invalid_argument for a bad seat
  // or a group with an unbounded wall (its reach would be infinite).
  void set_tilt_seat(std::uint32_t group, const TiltSeat& seat);

  // --- integration settings ---
  // Refuses dt <= 0 and dt above the stable limit, with a message that gives the limit.
  void set_time_step(double dt);
  double time_step() const { return dt_; }
  StableStep stable_time_step() const;  // Rayleigh step of the smallest-step sphere
  void set_gravity(const Vec3& g) { gravity_ = g; }
  const Vec3& gravity() const { return gravity_; }
  // YADE NewtonIntegrator.damping (0 = off); damp_gravity as YADE's dampGravity.
  void set_numerical_damping(double lambda, bool damp_gravity = true);
  double numerical_damping() const { return damping_; }
  // Verlet skin; 0 means a tenth of the smallest radius at the next build.
  void set_skin(double skin);
  double skin() const;

  // --- running ---
  // Called every step after the contact forces and the wall drivers, before anything moves, like a
  // YADE PyRunner between InteractionLoop and NewtonIntegrator: prescribed motions of bodies, servos
  // on bodies. Not part of snapshots (attach it again after loading).
  using StepHook = std::function<void(Simulation&)>;
  void set_after_forces(StepHook hook) { after_forces_ = std::move(hook); }
  void step();
  void run(std::uint64_t steps);
  double time() const { return time_; }
  std::uint64_t step_count() const { return steps_; }

  // --- results ---
  const PairList& sphere_pairs() const { return lists_.spheres; }
  const PairList& wall_pairs() const { return lists_.walls; }
  std::uint64_t list_builds() const { return lists_.builds; }
  ContactStatistics contact_statistics() const;
  double kinetic_energy() const;          // J, translation and rotation of dynamic clumps
  std::string law() const { return law_name_; }
  const nlohmann::json& law_options() const { return law_options_; }

  // --- snapshots (io/snapshot.cpp) ---
  // Everything a restart needs to continue bit for bit, plus `user` (JSON the caller wants back).
  void save_snapshot(const std::filesystem::path& path, const nlohmann::json& user = nlohmann::json::object()) const;
  // A non-empty `law` replaces the snapshot's law (contacts keep their history; the pair constants
  // are combined again by the new law).
  static Simulation load_snapshot(const std::filesystem::path& path, nlohmann::json* user = nullptr,
                                  const std::string& law = "", const nlohmann::json& law_options = nlohmann::json::object());

 private:
  friend struct SnapshotAccess;
  std::vector<PlacedWall> placed_walls() const;
  void rebuild();
  void sum_wall_groups(std::span<const PlacedWall> placed);
  void drive_walls();
  void move_walls();
  void integrate();
  std::uint32_t sphere_pair_type(std::uint32_t i, std::uint32_t j);
  std::uint32_t wall_pair_type(std::uint32_t w, std::uint32_t s);
  CombineFn combiner() const;

  std::string law_name_;
  nlohmann::json law_options_;
  std::unique_ptr<ForceLoop> law_;
  std::vector<Material> materials_;
  PairTable table_;
  Spheres spheres_;
  Clumps clumps_;
  std::vector<Wall> walls_;
  std::vector<WallGroup> groups_;
  NeighbourLists lists_;
  bool lists_dirty_ = true;
  // The two largest clump displacements since the last build (TwoLargest), measured as the
  // integrator moves them; negative when unknown (after loading), then both taken as the largest
  // sphere displacement before the next step.
  TwoLargest drift_{-1, -1};
  ShareBalance integrate_balance_;  // how threads split the clumps
  double skin_ = 0;
  double dt_ = 0;
  Vec3 gravity_ = Vec3::Zero();
  double damping_ = 0;
  bool damp_gravity_ = true;
  double time_ = 0;
  std::uint64_t steps_ = 0;
  StepHook after_forces_;
};

}  // namespace ballast::dem
