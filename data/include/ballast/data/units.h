#pragma once
// Units that lab exports write for the quantities of a recording, and their SI factors.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ballast::data {

enum class Dimension { time, force, length };

// The factor to SI (s, N, m) of a unit such as "kN", "mm", "µm", "min"; nullopt when unknown or of
// another dimension. Accepts common spellings (case of SI prefixes kept: "mm" is not "Mm").
std::optional<double> si_factor(std::string_view unit, Dimension d);
std::vector<std::string> known_units(Dimension d);  // for error messages

}  // namespace ballast::data
