#pragma once
// Contact laws by name. A law's .cpp registers itself with one line,
//   BALLAST_REGISTER_LAW(HertzMindlin);
// which instantiates the force loop for it; the engine then finds it by its name ("hertz_mindlin").
// solver/CMakeLists.txt links the library whole, so a law file that nothing else references is
// still part of every program.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/dem/contact/force_loop.h"

namespace ballast::dem {

using ForceLoopFactory = std::unique_ptr<ForceLoop> (*)(const nlohmann::json& params, const std::string& where);

// Returns true so that it can initialise a static; throws std::logic_error for a name used twice.
bool register_law(const std::string& name, ForceLoopFactory make);

// The law's force loop with its options parsed from params (where names them in messages).
// Throws ConfigError naming the known laws for an unknown name.
std::unique_ptr<ForceLoop> make_force_loop(const std::string& name, const nlohmann::json& params,
                                           const std::string& where);

std::vector<std::string> registered_laws();  // sorted

}  // namespace ballast::dem

#define BALLAST_REGISTER_LAW(Law)                          \
  [[maybe_unused]] static const bool ballast_law_##Law = \
      ::ballast::dem::register_law(Law::name, &::ballast::dem::make_law_force_loop<Law>)
