#pragma once
// What every law modifier (law_registry.h) is: the wrapped law's pass, then the modifier's own pass
// over the same pairs, which reads the law's results and changes forces, torques or history.
#include <memory>

#include "ballast/dem/contact/force_loop.h"

namespace ballast::dem {

class ModifierLoop : public ForceLoop {
 public:
  explicit ModifierLoop(std::unique_ptr<ForceLoop> base) : base_(std::move(base)) {}
  const char* law() const final { return base_->law(); }
  PairConstants combine(const Material& a, const Material& b, double r0) const final {
    return base_->combine(a, b, r0);
  }
  void sphere_pairs(const ForceContext& ctx, PairList& pl) const final {
    base_->sphere_pairs(ctx, pl);
    after_sphere_pairs(ctx, pl);
  }
  void wall_pairs(const ForceContext& ctx, PairList& pl) const final {
    base_->wall_pairs(ctx, pl);
    after_wall_pairs(ctx, pl);
  }

 protected:
  virtual void after_sphere_pairs(const ForceContext& ctx, PairList& pl) const = 0;
  virtual void after_wall_pairs(const ForceContext& ctx, PairList& pl) const = 0;

 private:
  std::unique_ptr<ForceLoop> base_;
};

}  // namespace ballast::dem
