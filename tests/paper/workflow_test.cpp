// The paper's workflow at the quick profile, end to end, from an empty results folder (issue 10):
// every table cell a finite number, every figure non-empty, the report referring only to files that
// exist; then one material edit, after which exactly the dependent jobs run (read from provenance).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = BALLAST_SOURCE_DIR;
const fs::path kBuild = BALLAST_BINARY_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

class PaperWorkflow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work_ = fs::temp_directory_path() / ("paper-workflow-" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_ / "paper" / "build");
    fs::create_directories(work_ / "build");
    fs::copy(kSource / "config", work_ / "config", fs::copy_options::recursive);
    fs::create_directory_symlink(kSource / "pipeline", work_ / "pipeline");
    fs::create_directory_symlink(kSource / "paper" / "figures", work_ / "paper" / "figures");
    fs::create_symlink(kSource / "paper" / "reference.json", work_ / "paper" / "reference.json");
    fs::create_directories(work_ / "data");
    fs::create_symlink(kSource / "data" / "surrogate-targets.json", work_ / "data" / "surrogate-targets.json");
    fs::create_directory_symlink(kBuild, work_ / "build" / "release");
  }
  static void TearDownTestSuite() {
    if (!::testing::Test::HasFailure()) fs::remove_all(work_);
  }
  static int flow(const std::string& args) {
    const std::string cmd = "cd " + work_.string() + " && build/release/bin/flow -s pipeline/paper.flow -j 2 " + args +
                            " --config workflow.profile=quick > flow.out 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static nlohmann::json provenance() {
    const std::string cmd = "cd " + work_.string() + " && build/release/bin/flow -s pipeline/paper.flow --provenance > prov.json";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return nlohmann::json::parse(read(work_ / "prov.json"));
  }
  static fs::path work_;
};
fs::path PaperWorkflow::work_;

TEST_F(PaperWorkflow, QuickRunThenOneEditRerunsExactlyItsDependants) {
  ASSERT_EQ(flow(""), 0) << read(work_ / "flow.out");

  // Tables: every value cell ("ours") a finite number.
  for (int n = 1; n <= 4; ++n) {
    std::ifstream csv(work_ / "paper/build/tables" / ("table" + std::to_string(n) + ".csv"));
    ASSERT_TRUE(csv) << "table" << n;
    std::string line;
    std::getline(csv, line);
    std::stringstream header(line);
    std::vector<std::string> names;
    for (std::string f; std::getline(header, f, ',');) names.push_back(f);
    int rows = 0;
    while (std::getline(csv, line)) {
      ++rows;
      std::stringstream row(line);
      std::vector<std::string> cells;
      for (std::string f; std::getline(row, f, ',');) cells.push_back(f);
      for (size_t c = 0; c < names.size(); ++c) {
        const bool ours = names[c].find(" [") != std::string::npos && names[c].find("(paper)") == std::string::npos &&
                          names[c].find("(difference)") == std::string::npos;
        if (!ours) continue;
        ASSERT_LT(c, cells.size()) << "table" << n << ": " << line;
        EXPECT_TRUE(std::isfinite(std::strtod(cells[c].c_str(), nullptr)) && !cells[c].empty())
            << "table" << n << " column " << names[c] << ": '" << cells[c] << "'";
      }
    }
    EXPECT_GT(rows, 0) << "table" << n;
  }
  // Figures: PNG and SVG non-empty.
  for (int n : {3, 4, 5, 6, 7, 9, 10, 11})
    for (const char* ext : {".png", ".svg"}) {
      const fs::path f = work_ / "paper/build/figures" / ("fig" + std::to_string(n) + ext);
      ASSERT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 1000u) << f;
    }
  // Report: every local file it links exists; it says the recordings are surrogate.
  const std::string md = read(work_ / "paper/build/report.md");
  EXPECT_NE(md.find("SURROGATE"), std::string::npos);
  std::regex link(R"(\]\(([^)#:]+)\))");
  int links = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it, ++links)
    EXPECT_TRUE(fs::exists(work_ / "paper/build" / (*it)[1].str())) << (*it)[1].str();
  EXPECT_GE(links, 16);
  EXPECT_TRUE(fs::exists(work_ / "paper/build/index.html"));

  // Edit Kieselkalk's Young's modulus.
  const int before = provenance()["last_run"].get<int>();
  nlohmann::json config = nlohmann::json::parse(read(work_ / "config/paper.json"));
  config["materials"]["kieselkalk"]["young"] = "28 GPa";
  std::ofstream(work_ / "config/paper.json") << config.dump(2);
  ASSERT_EQ(flow("-n"), 0);
  EXPECT_NE(read(work_ / "flow.out").find("\"30 GPa\" -> \"28 GPa\""), std::string::npos) << read(work_ / "flow.out");
  ASSERT_EQ(flow(""), 0) << read(work_ / "flow.out");
  const nlohmann::json prov = provenance();
  ASSERT_EQ(prov["last_run"].get<int>(), before + 1);
  std::set<std::string> ran;
  for (const auto& r : prov["records"])
    if (r["run"].get<int>() == before + 1) ran.insert(r["key"].get<std::string>());
  ASSERT_FALSE(ran.empty());
  // Expected: every job of the Kieselkalk model, the three per-model config files (rewritten, two of
  // them byte-identical, which stops their dependants), the tables, Fig. 10 and the report.
  for (const std::string& key : ran) {
    // model=kieselkalk_cdm, or ballast=kieselkalk for the comparisons with its recordings
    const bool kieselkalk_job = key.find("kieselkalk") != std::string::npos;
    const bool expected_shared = key.starts_with("model_config") || key.starts_with("tables") ||
                                 key.starts_with("fig10") || key.starts_with("report");
    EXPECT_TRUE(kieselkalk_job || expected_shared) << "unexpected rerun: " << key;
  }
  int kieselkalk_sims = 0;
  for (const std::string& key : ran)
    if (key.starts_with("simulate_") && key.find("kieselkalk_cdm") != std::string::npos) ++kieselkalk_sims;
  // quick: 2 repeats x (1 compression + 3 shear)
  EXPECT_EQ(kieselkalk_sims, 8);
  for (const char* key : {"tables", "fig10", "report"})
    EXPECT_TRUE(std::any_of(ran.begin(), ran.end(), [&](const std::string& k) { return k.starts_with(key); })) << key;
}

}  // namespace
