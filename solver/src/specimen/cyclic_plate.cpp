#include "ballast/dem/specimen/cyclic_plate.h"

#include <stdexcept>

namespace ballast::dem {

CyclicPlate::CyclicPlate(double speed, double upper_force) : speed_(speed), upper_force_(upper_force) {
  if (!(speed > 0) || !(upper_force > 0))
    throw std::invalid_argument("pre-compaction plate: speed and upper force must be > 0");
}

Vec3 CyclicPlate::velocity(const WallGroup& plate, double, double) {
  // The plate faces down: the specimen pushes it in +z.
  if (pressing_ && plate.force.z() >= upper_force_) pressing_ = false;
  if (!pressing_ && plate.contacts == 0) {
    pressing_ = true;
    ++cycles_;
  }
  return Vec3(0, 0, pressing_ ? -speed_ : speed_);
}

nlohmann::json CyclicPlate::save() const { return {{"pressing", pressing_}, {"cycles", cycles_}}; }

void CyclicPlate::load(const nlohmann::json& state) {
  pressing_ = state.at("pressing").get<bool>();
  cycles_ = state.at("cycles").get<int>();
}

}  // namespace ballast::dem
