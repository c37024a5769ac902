// Rebuilds Tables 1-4 of the paper from the workflow's results, beside the published values.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "ballast/paper/paper_tables.h"

int main(int argc, char** argv) {
  CLI::App app{"Rebuild Tables 1-4 (Markdown, CSV, LaTeX) from results/compare/* and paper/reference.json"};
  std::string reference = "paper/reference.json", config = "config/paper.json", profile, results = "results",
              out = "paper/build/tables";
  app.add_option("--reference", reference, "published numbers")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--config", config, "study configuration")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "profile the results were made with");
  app.add_option("--results", results, "results folder")->capture_default_str();
  app.add_option("--out", out, "folder for table1..4.{md,csv,tex}")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::ifstream ref(reference);
    ballast::paper::TableInputs in{nlohmann::json::parse(ref), ballast::load_study(config, profile), results};
    for (const auto& t : ballast::paper::all_tables(in)) {
      ballast::paper::write_table(t, out);
      if (!t.all_cells_finite()) std::cerr << "make-tables: warning: " << t.id << " has cells without a number\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "make-tables: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
