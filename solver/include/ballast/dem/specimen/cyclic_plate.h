#pragma once
// The pre-compaction plate of the paper's Sect. 3.3: it moves down at a constant speed until the
// specimen pushes back with the upper force, then up at the same speed until it touches nothing;
// that completes a cycle, and it goes down again.
#include <cstdint>

#include "ballast/dem/model/walls.h"

namespace ballast::dem {

class CyclicPlate final : public WallDriver {
 public:
  CyclicPlate(double speed, double upper_force);  // m/s, N; throws std::invalid_argument if <= 0

  Vec3 velocity(const WallGroup& plate, double time, double dt) override;
  nlohmann::json save() const override;
  void load(const nlohmann::json& state) override;

  int cycles() const { return cycles_; }  // completed
  bool pressing() const { return pressing_; }

 private:
  double speed_, upper_force_;
  bool pressing_ = true;
  int cycles_ = 0;
};

}  // namespace ballast::dem
