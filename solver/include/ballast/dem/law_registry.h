#pragma once
// Contact laws by name. A law's .cpp registers itself with one line,
//   BALLAST_REGISTER_LAW(HertzMindlin);
// which instantiates the force loop for it; the engine then finds it by its name ("hertz_mindlin").
// A law modifier adds physics to whichever law runs (rolling resistance, abrasion): it registers a
// key, and a law's options that hold the key get the law's loop wrapped by it,
//   {"rolling_resistance": {"coefficient": 0.1}}
// The law itself never sees the modifier's block.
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

using ForceLoopModifier = std::unique_ptr<ForceLoop> (*)(std::unique_ptr<ForceLoop> base, const nlohmann::json& options,
                                                         const std::string& where);

// Returns true so that it can initialise a static; throws std::logic_error for a key used twice.
bool register_law_modifier(const std::string& key, ForceLoopModifier wrap);

// The law's force loop with its options parsed from params (where names them in messages), wrapped
// by the modifiers whose keys params holds, in the order of their keys. Throws ConfigError naming
// the known laws for an unknown name.
std::unique_ptr<ForceLoop> make_force_loop(const std::string& name, const nlohmann::json& params,
                                           const std::string& where);

std::vector<std::string> registered_laws();           // sorted
std::vector<std::string> registered_law_modifiers();  // sorted

}  // namespace ballast::dem

#define BALLAST_REGISTER_LAW(Law)                          \
  [[maybe_unused]] static const bool ballast_law_##Law = \
      ::ballast::dem::register_law(Law::name, &::ballast::dem::make_law_force_loop<Law>)
