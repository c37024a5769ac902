// Prints the recordings of an index (parse-recordings' index.json) that match a ballast, a test kind
// and a normal load, one path per line: the workflow selects a test series without knowing file names.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
  CLI::App app{"List the recordings of an index.json matching ballast, test kind and normal load"};
  std::string index_file, ballast, test;
  int load_rank = 0;
  app.add_option("index", index_file, "index.json written by parse-recordings")->required()->check(CLI::ExistingFile);
  app.add_option("--ballast", ballast, "ballast name")->required();
  app.add_option("--test", test, "compression or shear")->required()->check(CLI::IsMember({"compression", "shear"}));
  app.add_option("--load-rank", load_rank,
                 "shear only: the n-th smallest distinct normal load of that ballast's tests (1-based)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  std::ifstream in(index_file);
  const nlohmann::json index = nlohmann::json::parse(in, nullptr, false);
  if (index.is_discarded() || !index.contains("recordings") || !index["recordings"].is_array()) {
    std::cerr << "select-recordings: error: " << index_file << ": expected an object with a \"recordings\" array\n";
    return 1;
  }
  std::vector<nlohmann::json> matches;
  std::set<double> loads;
  for (const auto& r : index["recordings"]) {
    if (r.value("ballast", "") != ballast || r.value("test_kind", "") != test) continue;
    matches.push_back(r);
    loads.insert(r.value("normal_load", 0.0));
  }
  if (load_rank > 0) {
    if (static_cast<size_t>(load_rank) > loads.size()) {
      std::cerr << "select-recordings: error: " << index_file << ": " << ballast << " has " << loads.size() << " "
                << test << " loads, no load of rank " << load_rank << "\n";
      return 1;
    }
    const double load = *std::next(loads.begin(), load_rank - 1);
    std::erase_if(matches, [&](const nlohmann::json& r) { return r.value("normal_load", 0.0) != load; });
  }
  if (matches.empty()) {
    std::cerr << "select-recordings: error: " << index_file << ": no " << test << " recording of '" << ballast << "'\n";
    return 1;
  }
  const auto dir = std::filesystem::path(index_file).parent_path();
  for (const auto& r : matches) std::cout << (dir / r.value("file", "")).string() << "\n";
  return 0;
}
