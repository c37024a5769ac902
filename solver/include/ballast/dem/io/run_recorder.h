#pragma once
// The time series of a generic run in the results schema: time, kinetic energy, contact statistics
// and, per wall group, force and displacement components ("<group>_force_z" in N, ...).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/dem/simulation.h"
#include "ballast/recording.h"

namespace ballast::dem {

class RunRecorder {
 public:
  void record(const Simulation& sim);
  std::size_t rows() const { return rows_; }
  // Rows so far, to put into a checkpoint and take back on resume.
  nlohmann::json save() const;
  void load(const nlohmann::json& j);
  Recording recording(const nlohmann::json& parameters, const std::string& note) const;

 private:
  void add(const std::string& name, const std::string& unit, double value);
  std::vector<std::string> order_;
  std::map<std::string, std::pair<std::string, std::vector<double>>> channels_;
  std::size_t rows_ = 0;
};

}  // namespace ballast::dem
