#include "ballast/data/units.h"

#include <utility>

namespace ballast::data {

namespace {

struct Unit {
  const char* spelling;
  Dimension dimension;
  double factor;
};

// "µ" appears as U+00B5 (micro sign) or U+03BC (Greek mu) depending on the exporting software.
constexpr Unit kUnits[] = {
    {"s", Dimension::time, 1.0},       {"sec", Dimension::time, 1.0},   {"sek", Dimension::time, 1.0},
    {"ms", Dimension::time, 1e-3},     {"min", Dimension::time, 60.0},  {"h", Dimension::time, 3600.0},
    {"N", Dimension::force, 1.0},      {"kN", Dimension::force, 1e3},   {"KN", Dimension::force, 1e3},
    {"MN", Dimension::force, 1e6},     {"daN", Dimension::force, 10.0},
    {"m", Dimension::length, 1.0},     {"cm", Dimension::length, 1e-2}, {"mm", Dimension::length, 1e-3},
    {"um", Dimension::length, 1e-6},   {"\xC2\xB5m", Dimension::length, 1e-6},
    {"\xCE\xBCm", Dimension::length, 1e-6},
};

}  // namespace

std::optional<double> si_factor(std::string_view unit, Dimension d) {
  for (const Unit& u : kUnits)
    if (u.dimension == d && unit == u.spelling) return u.factor;
  return std::nullopt;
}

std::vector<std::string> known_units(Dimension d) {
  std::vector<std::string> names;
  for (const Unit& u : kUnits)
    if (u.dimension == d) names.emplace_back(u.spelling);
  return names;
}

}  // namespace ballast::data
