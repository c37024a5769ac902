#include "ballast/dem/specimen/precompact.h"

#include <memory>
#include <sstream>
#include <stdexcept>

#include "ballast/dem/specimen/cyclic_plate.h"
#include "ballast/dem/specimen/porosity.h"

namespace ballast::dem {

PrecompactResult precompact(Simulation& sim, const SpecimenBox& box, const PrecompactSettings& settings,
                            const ProgressFn& progress) {
  if (settings.max_cycles < 1 || !(settings.solid_volume > 0) || !(settings.max_cycle_time > 0) ||
      !(settings.target_porosity > 0 && settings.target_porosity < 1))
    throw std::invalid_argument(
        "pre-compaction: needs max cycles >= 1, a solid volume > 0, a max cycle time > 0 and a target "
        "porosity in (0, 1)");
  auto plate = std::make_shared<CyclicPlate>(settings.speed, settings.upper_force);
  sim.set_driver(box.plate_group, plate);

  PrecompactResult r;
  const double start = sim.time();
  double cycle_start = start;
  while (!r.reached_target && static_cast<int>(r.porosity.size()) < settings.max_cycles) {
    sim.step();
    ++r.steps;
    if (plate->cycles() > static_cast<int>(r.porosity.size())) {
      r.porosity.push_back(porosity(settings.solid_volume, box.length, box.width, box.plate_height(sim)));
      r.reached_target = r.porosity.back() <= settings.target_porosity;
      cycle_start = sim.time();
    } else if (sim.time() - cycle_start > settings.max_cycle_time) {
      std::ostringstream msg;
      msg << "pre-compaction: cycle " << r.porosity.size() + 1 << " did not end within "
          << settings.max_cycle_time << " s (plate force " << box.plate_force(sim) << " N, upper force "
          << settings.upper_force << " N, plate at " << box.plate_height(sim) << " m)";
      throw std::runtime_error(msg.str());
    }
    if (progress && r.steps % 1000 == 0) {
      std::ostringstream status;
      status.precision(4);
      status << "cycle " << r.porosity.size() + 1 << " of at most " << settings.max_cycles << ", "
             << (plate->pressing() ? "pressing" : "lifting") << ", force " << box.plate_force(sim) << " N";
      if (!r.porosity.empty()) status << ", porosity " << r.porosity.back();
      progress({"pre-compaction", sim.time() - start, r.steps,
                static_cast<double>(r.porosity.size()) / settings.max_cycles, status.str()});
    }
  }
  sim.set_driver(box.plate_group, nullptr);
  sim.wall_group(box.plate_group).velocity.setZero();
  r.time = sim.time() - start;
  return r;
}

}  // namespace ballast::dem
