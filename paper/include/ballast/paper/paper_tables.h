#pragma once
// Tables 1-4 of the paper from the workflow's results (layout in paper/README.md) and
// paper/reference.json.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "ballast/config.h"
#include "ballast/paper/table.h"

namespace ballast::paper {

struct TableInputs {
  nlohmann::json reference;          // paper/reference.json
  Study study;                       // the configuration the results were made with
  std::filesystem::path results;     // the results folder
};

Table table1_materials(const TableInputs& in);
Table table2_compression(const TableInputs& in);
Table table3_dilation(const TableInputs& in);
Table table4_friction(const TableInputs& in);
std::vector<Table> all_tables(const TableInputs& in);

// Where the workflow puts the comparison of a model with its ballast's recordings.
std::filesystem::path compression_comparison(const std::filesystem::path& results, const std::string& model);
std::filesystem::path shear_comparison(const std::filesystem::path& results, const std::string& model,
                                       std::size_t load_index);  // 1-based, as in the file names

}  // namespace ballast::paper
