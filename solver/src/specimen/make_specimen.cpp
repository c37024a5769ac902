#include "ballast/dem/specimen/make_specimen.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "ballast/dem/specimen/porosity.h"
#include "ballast/dem/specimen/precompact.h"
#include "ballast/dem/specimen/settle.h"
#include "ballast/version.h"

namespace ballast::dem {

SpecimenSettings specimen_settings(const Study& study, const std::string& model, std::uint64_t seed) {
  const auto found = study.models.find(model);
  if (found == study.models.end())
    throw ConfigError(study.file.string() + ": models: no model named '" + model + "'");
  SpecimenSettings s;
  s.model = model;
  s.clump = study.clump;
  s.ballast = study.material(found->second.material);
  s.box = study.material(study.box_material);
  s.law = found->second.law;
  s.recipe = study.specimen;
  s.time_step_safety = study.simulation.time_step_safety;
  s.density_scale = study.simulation.density_scale;
  s.seed = seed;
  return s;
}

namespace {

Material scaled(Material m, double density_scale) {
  m.density *= density_scale;
  return m;
}

void add_cloud(Simulation& sim, const SpecimenCloud& cloud, std::uint32_t material) {
  for (const ClumpPose& pose : cloud.poses)
    sim.add_clump(sphere_centres(cloud.clump, pose), cloud.clump.radii, material);
}

}  // namespace

Specimen make_specimen(const SpecimenSettings& settings, const SpecimenCloud& cloud, const ProgressFn& progress) {
  const auto started = std::chrono::steady_clock::now();
  const std::clock_t cpu_started = std::clock();
  const SpecimenRecipe& recipe = settings.recipe;
  const ClumpTemplate& clump = cloud.clump;
  const int count = cloud.count;

  Specimen sp{Simulation(settings.law, settings.law_options), {}, {}};
  Simulation& sim = sp.sim;
  const std::uint32_t ballast = sim.add_material(scaled(settings.ballast, settings.density_scale));
  const std::uint32_t steel = sim.add_material(scaled(settings.box, settings.density_scale));
  add_cloud(sim, cloud, ballast);
  const double cloud_top = highest_sphere_top(sim);
  sp.box = add_specimen_box(sim, recipe.box.length, recipe.box.width, cloud_top + clump.longest_axis, steel);
  const double g = settings.gravity / settings.density_scale;
  sim.set_gravity(Vec3(0, 0, -g));
  sim.set_time_step(settings.time_step_safety * sim.stable_time_step().limit);

  SettleSettings settle_settings;
  settle_settings.ballast = ballast;
  settle_settings.friction = recipe.settling_friction;
  settle_settings.damping = recipe.settling_damping;
  settle_settings.energy_ratio = settings.settle_energy_ratio;
  settle_settings.clump_size = clump.longest_axis;
  settle_settings.min_time = std::sqrt(2.0 * cloud_top / g);
  settle_settings.max_time = 10.0 * settle_settings.min_time;
  const SettleResult settled = settle(sim, settle_settings, progress);

  sp.box.place_plate(sim, highest_sphere_top(sim));
  PrecompactSettings pc;
  pc.speed = recipe.precompaction_speed;
  pc.upper_force = recipe.precompaction_force;
  pc.target_porosity = recipe.target_porosity;
  pc.max_cycles = recipe.precompaction_max_cycles;
  pc.solid_volume = count * clump.volume;
  const Material ballast_material = sim.materials()[ballast];
  if (recipe.precompaction_friction) {
    Material lowered = ballast_material;
    lowered.friction = *recipe.precompaction_friction;
    sim.set_material(ballast, lowered);
  }
  const PrecompactResult compacted = precompact(sim, sp.box, pc, progress);
  sim.set_material(ballast, ballast_material);

  SpecimenInfo& info = sp.info;
  info.model = settings.model;
  info.material = settings.ballast.name;
  info.law = settings.law;
  info.seed = settings.seed;
  info.clumps = count;
  info.solid_volume = pc.solid_volume;
  info.cycle_porosity = compacted.porosity;
  info.porosity = compacted.porosity.back();
  info.target_porosity = recipe.target_porosity;
  info.reached_target = compacted.reached_target;
  info.height = sp.box.plate_height(sim);
  info.settled = settled.settled;
  info.settling_time = settled.time;
  info.precompaction_time = compacted.time;
  info.steps = sim.step_count();
  info.time_step = sim.time_step();
  info.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  info.cpu_time = static_cast<double>(std::clock() - cpu_started) / CLOCKS_PER_SEC;
  info.code_version = code_version();
  return sp;
}

nlohmann::json SpecimenInfo::to_json() const {
  return {{"model", model},
          {"material", material},
          {"law", law},
          {"seed", seed},
          {"clumps", clumps},
          {"solid_volume", solid_volume},
          {"porosity", porosity},
          {"target_porosity", target_porosity},
          {"reached_target", reached_target},
          {"cycle_porosity", cycle_porosity},
          {"height", height},
          {"settled", settled},
          {"settling_time", settling_time},
          {"precompaction_time", precompaction_time},
          {"steps", steps},
          {"time_step", time_step},
          {"wall_time", wall_time},
          {"cpu_time", cpu_time},
          {"code_version", code_version}};
}

SpecimenInfo SpecimenInfo::from_json(const nlohmann::json& j) {
  SpecimenInfo i;
  j.at("model").get_to(i.model);
  j.at("material").get_to(i.material);
  j.at("law").get_to(i.law);
  j.at("seed").get_to(i.seed);
  j.at("clumps").get_to(i.clumps);
  j.at("solid_volume").get_to(i.solid_volume);
  j.at("porosity").get_to(i.porosity);
  j.at("target_porosity").get_to(i.target_porosity);
  j.at("reached_target").get_to(i.reached_target);
  j.at("cycle_porosity").get_to(i.cycle_porosity);
  j.at("height").get_to(i.height);
  j.at("settled").get_to(i.settled);
  j.at("settling_time").get_to(i.settling_time);
  j.at("precompaction_time").get_to(i.precompaction_time);
  j.at("steps").get_to(i.steps);
  j.at("time_step").get_to(i.time_step);
  j.at("wall_time").get_to(i.wall_time);
  j.at("cpu_time").get_to(i.cpu_time);
  j.at("code_version").get_to(i.code_version);
  return i;
}

void save_specimen(const Specimen& specimen, const std::filesystem::path& path) {
  specimen.sim.save_snapshot(path, {{"specimen", specimen.info.to_json()}});  // atomic itself
}

SpecimenInfo read_specimen_info(const std::filesystem::path& path, Simulation* sim) {
  nlohmann::json user;
  Simulation loaded = Simulation::load_snapshot(path, &user);
  if (!user.contains("specimen"))
    throw std::invalid_argument(path.string() + ": a snapshot, but not of a specimen (no 'specimen' record)");
  SpecimenInfo info = SpecimenInfo::from_json(user.at("specimen"));
  if (sim) *sim = std::move(loaded);
  return info;
}

}  // namespace ballast::dem
