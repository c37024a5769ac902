#pragma once
// The diagnosis's catalogue of candidate physics. A mechanism is one file under solver/src/mechanisms/
// with one registration line,
//   BALLAST_REGISTER_MECHANISM(ContactCreep);
// It knows nothing of any data: it says what it models (a paragraph a DEM user can check), which
// parameters it has (the main one first, with a typical value chosen from the literature or the
// paper's rules of thumb) and how it changes a model variant when switched on.
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/config.h"

namespace ballast::dem {

// What one forward simulation runs: the ballast material, the contact law with its options, and
// the instrument (what the measuring chain adds to the specimen's own response).
struct ModelVariant {
  Material ballast;
  std::string law;
  nlohmann::json law_options = nlohmann::json::object();
  double frame_compliance = 0;  // m/N, deflection of the frame the position sensors are mounted on
  double plate_tilt_compliance = 0;  // rad/(N m), of the plate's seat (0: the plate stays level)

  nlohmann::json to_json() const;  // every field: a cache key and a record of what ran
  bool operator==(const ModelVariant&) const = default;
};

struct MechanismParameter {
  std::string name;       // configuration key, e.g. "sigma_max"
  std::string dimension;  // parse_quantity's dimension ("pressure", "time", ...), for unit strings
  double typical = 0;     // SI; the sensitivity step uses it
  double lo = 0, hi = 0;  // SI, admissible range (refits stay inside)
  // The effect grows roughly as value^strength_exponent (compliance: 1; a creep time: -1), so that a
  // refit can start from the amplitude the ranking fitted to the typical step.
  double strength_exponent = 1;
};

// A parameter of the model itself (of the variant's ballast) that a refit may recalibrate together
// with a mechanism it trades off against: contact yielding softens the contacts, so a Young's
// modulus fitted without it comes out too high (the paper's Hertz-Mindlin set has 150 GPa, its CDM
// set 60 GPa).
struct ModelParameter {
  std::string name;       // "young", "friction"
  std::string dimension;  // as MechanismParameter's
  double Material::*field;
  double lo = 0, hi = 0;  // SI, admissible range
};

// Throws ConfigError naming the known ones.
const ModelParameter& find_model_parameter(const std::string& name);

class Mechanism {
 public:
  virtual ~Mechanism() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  // The typical values may depend on the variant (e.g. sigma_max = E/100 for its E).
  virtual std::vector<MechanismParameter> parameters(const ModelVariant& base) const = 0;
  // Whether it can be switched on in this variant (e.g. creep needs the CDM's damaged contacts).
  virtual bool applicable(const ModelVariant&) const { return true; }
  // Switches it on with `values` (SI, in parameters() order). Throws ConfigError for a value outside
  // its range or a variant it does not apply to.
  virtual void apply(ModelVariant& v, std::span<const double> values) const = 0;
  // What a refit of this mechanism recalibrates together with its main parameter: names of its own
  // further parameters and of model parameters (find_model_parameter) its effect trades off against.
  virtual std::vector<std::string> partners() const { return {}; }
};

bool register_mechanism(std::unique_ptr<Mechanism> m);  // throws std::logic_error for a name used twice
const Mechanism& find_mechanism(const std::string& name);  // throws ConfigError naming the known ones
std::vector<const Mechanism*> registered_mechanisms();     // sorted by name

// The typical values of m's parameters for v.
std::vector<double> typical_values(const Mechanism& m, const ModelVariant& v);

// Switches on the mechanisms of a configuration block {"contact_creep": {"creep_time": "0.5 s"}, ...}:
// parameters not given take their typical values; numbers are SI, strings carry units. Throws
// ConfigError naming `where` and the key for an unknown mechanism or parameter or a bad value.
void apply_mechanisms(ModelVariant& v, const nlohmann::json& block, const std::string& where);

// A parameter's value: SI numbers as they are, strings with a unit through parse_quantity, or for
// the "compliance" dimension (which the configuration loader lacks) in m/N, um/kN or mm/kN.
double parse_parameter(const nlohmann::json& value, const std::string& dimension, const std::string& where);

// Checks a value against its range; `mechanism` and the parameter's name go into the message.
void check_range(const std::string& mechanism, const MechanismParameter& p, double value);

}  // namespace ballast::dem

#define BALLAST_REGISTER_MECHANISM(Type)                         \
  [[maybe_unused]] static const bool ballast_mechanism_##Type = \
      ::ballast::dem::register_mechanism(std::make_unique<Type>())
