#include "ballast/paper/paper_tables.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "ballast/recording.h"

namespace ballast::paper {
namespace fs = std::filesystem;
namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": missing (has the workflow made it?)");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(p.string() + ": not valid JSON");
  return j;
}

// A number at a JSON pointer, or empty when the value is null (a metric that could not be computed).
std::optional<double> number_at(const nlohmann::json& j, const std::string& pointer, const fs::path& file) {
  const nlohmann::json::json_pointer ptr(pointer);
  if (!j.contains(ptr)) throw std::runtime_error(file.string() + ": no " + pointer);
  const auto& v = j.at(ptr);
  if (v.is_null()) return std::nullopt;
  if (!v.is_number()) throw std::runtime_error(file.string() + ": " + pointer + " is not a number");
  return v.get<double>();
}

std::optional<double> ref_number(const nlohmann::json& j) {
  return j.is_number() ? std::optional<double>(j.get<double>()) : std::nullopt;
}

std::string capitalised(std::string name) {
  if (!name.empty()) name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  return name;
}

std::string law_label(const std::string& law) {
  if (law == "cdm") return "CDM";
  if (law == "hertz_mindlin") return "Hertz-Mindlin";
  return law;
}

std::string model_label(const Model& m) { return capitalised(m.ballast) + " (" + law_label(m.law) + ")"; }

// The paper's sim columns are its CDM simulations; other laws have no published row there.
bool is_paper_model(const Model& m, const nlohmann::json& ref) { return m.law == "cdm" && ref.contains(m.ballast); }

std::string kn(double newton) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g kN", newton / 1e3);
  return buf;
}

// The experiment side of a comparison names the recording it used; its metadata says whether it is
// a measurement or a surrogate.
bool experiment_is_surrogate(const nlohmann::json& comparison, const fs::path& file) {
  if (!comparison.contains("experiment") || !comparison["experiment"].is_string())
    throw std::runtime_error(file.string() + ": no \"experiment\" recording named");
  return read_hdf5(comparison["experiment"].get<std::string>()).meta.is_surrogate();
}

void add_provenance(Table& t, const TableInputs& in, bool surrogate) {
  if (surrogate)
    t.notes.push_back("**The experimental columns come from SURROGATE recordings** (constructed to match the "
                      "paper's published numbers, not measured): they show the pipeline works, not that the paper "
                      "is reproduced.");
  if (!in.study.profile.empty() && in.study.profile != "full")
    t.notes.push_back("Profile '" + in.study.profile + "': a reduced-scale smoke test, not the paper's scale; "
                      "forces and paths are those of the reduced box.");
}

// The models compared with ballast recordings, in the paper's order: the CDM per ballast, then the rest.
std::vector<std::string> ordered_models(const Study& s) {
  std::vector<std::string> out;
  for (const auto& b : s.ballasts)
    for (const auto& [name, m] : s.models)
      if (m.ballast == b && m.law == "cdm") out.push_back(name);
  for (const auto& [name, m] : s.models)
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  return out;
}

}  // namespace

fs::path compression_comparison(const fs::path& results, const std::string& model) {
  return results / "compare" / model / "compression.json";
}

fs::path shear_comparison(const fs::path& results, const std::string& model, std::size_t load_index) {
  return results / "compare" / model / ("shear_" + std::to_string(load_index) + ".json");
}

Table table1_materials(const TableInputs& in) {
  Table t{"table1", "Table 1: material parameters used in the simulations", {"material"},
          {"E [GPa]", "nu [-]", "mu [-]", "sigma_max [MPa]", "beta [-]", "rho [kg/m3]"}, {}, {}};
  const auto& ref = in.reference.at("table1_materials");
  for (const std::string name : {"calcite", "kieselkalk", "steel"}) {
    const Material& m = in.study.material(name == "steel" ? in.study.box_material : name);
    const auto& r = ref.at(name);
    Row row{{name == "steel" ? std::string("steel box") : capitalised(name)}, {}};
    row.cells.push_back({m.young / 1e9, ref_number(r.at("young")), 0});
    row.cells.push_back({m.poisson, ref_number(r.at("poisson")), 2});
    row.cells.push_back({m.friction, ref_number(r.at("friction")), 2});
    // Steel has no CDM parameters in the paper either: those cells carry 0 by definition (no yield).
    row.cells.push_back({m.sigma_max ? *m.sigma_max / 1e6 : 0.0, ref_number(r.at("sigma_max")), 0});
    row.cells.push_back({m.beta ? *m.beta : 0.0, ref_number(r.at("beta")), 4});
    row.cells.push_back({m.density, ref_number(r.at("density")), 2});
    t.rows.push_back(row);
  }
  t.notes.push_back("Ours: config/paper.json as used by the simulations. For the steel box the paper gives no "
                    "sigma_max or beta; ours shows 0 (purely elastic).");
  return t;
}

Table table2_compression(const TableInputs& in) {
  Table t{"table2", "Table 2: compression test, slopes B and relative error of the vertical path", {"model"},
          {"exp B [kN/mm]", "sim B [kN/mm]", "eps_rel(p) [-]"}, {}, {}};
  bool surrogate = false;
  const auto& ref = in.reference.at("table2_compression");
  const auto& hm = in.reference.at("hm_comparison");
  for (const std::string& model : ordered_models(in.study)) {
    const fs::path f = compression_comparison(in.results, model);
    const nlohmann::json c = read_json(f);
    surrogate |= experiment_is_surrogate(c, f);
    const Model& m = in.study.models.at(model);
    std::optional<double> exp_ref, sim_ref, err_ref;
    if (is_paper_model(m, ref)) {
      exp_ref = ref_number(ref[m.ballast].at("exp_B"));
      sim_ref = ref_number(ref[m.ballast].at("sim_B"));
      err_ref = ref_number(ref[m.ballast].at("rel_error_path"));
    } else if (m.law == "hertz_mindlin" && m.ballast == "calcite") {
      exp_ref = ref_number(hm.at("exp_slope_B_kN_per_mm"));
      sim_ref = ref_number(hm.at("slope_B_kN_per_mm"));
    }
    t.rows.push_back({{model_label(m)},
                      {{number_at(c, "/experiment_metrics/B_kN_per_mm", f), exp_ref, 0},
                       {number_at(c, "/simulation_metrics/B_kN_per_mm", f), sim_ref, 0},
                       {number_at(c, "/errors/eps_rel_vertical_path", f), err_ref, 5}}});
  }
  add_provenance(t, in, surrogate);
  t.notes.push_back("exp B is the slope of the time-shifted median of the recordings; sim B that of the median of the "
                    "simulation repeats; the Hertz-Mindlin row's paper values are from Sect. 4 (no error published).");
  return t;
}

namespace {

Table shear_table(const TableInputs& in, const std::string& id, const std::string& title,
                  const std::vector<std::string>& columns, const std::string& metric, const std::string& error,
                  const std::string& ref_key, const std::string& ref_exp, const std::string& ref_sim,
                  const std::string& ref_err) {
  Table t{id, title, {"model", "F_n"}, columns, {}, {}};
  bool surrogate = false;
  const auto& ref = in.reference.at(ref_key);
  for (const std::string& model : ordered_models(in.study)) {
    const Model& m = in.study.models.at(model);
    for (std::size_t i = 0; i < in.study.shear.normal_loads.size(); ++i) {
      const fs::path f = shear_comparison(in.results, model, i + 1);
      const nlohmann::json c = read_json(f);
      surrogate |= experiment_is_surrogate(c, f);
      std::optional<double> e, s, r;
      // The paper's rows are matched by position in the load programme (10, 20, 30 kN).
      if (is_paper_model(m, ref) && i < ref[m.ballast].size()) {
        e = ref_number(ref[m.ballast][i].at(ref_exp));
        s = ref_number(ref[m.ballast][i].at(ref_sim));
        r = ref_number(ref[m.ballast][i].at(ref_err));
      }
      t.rows.push_back({{model_label(m), kn(in.study.shear.normal_loads[i])},
                        {{number_at(c, "/experiment_metrics/" + metric, f), e, 1},
                         {number_at(c, "/simulation_metrics/" + metric, f), s, 1},
                         {number_at(c, "/errors/" + error, f), r, 2}}});
    }
  }
  add_provenance(t, in, surrogate);
  return t;
}

}  // namespace

Table table3_dilation(const TableInputs& in) {
  return shear_table(in, "table3", "Table 3: direct shear test, dilation angle psi and relative error of dilation",
                     {"exp psi [deg]", "sim psi [deg]", "eps_rel(v) [-]"}, "psi_deg", "eps_rel_dilation",
                     "table3_dilation", "exp_psi", "sim_psi", "rel_error_dilation");
}

Table table4_friction(const TableInputs& in) {
  return shear_table(in, "table4",
                     "Table 4: direct shear test, secant bulk friction angle phi and relative error of shear force",
                     {"exp phi [deg]", "sim phi [deg]", "eps_rel(sf) [-]"}, "phi_deg", "eps_rel_shear_force",
                     "table4_friction", "exp_phi", "sim_phi", "rel_error_shear_force");
}

std::vector<Table> all_tables(const TableInputs& in) {
  return {table1_materials(in), table2_compression(in), table3_dilation(in), table4_friction(in)};
}

}  // namespace ballast::paper
