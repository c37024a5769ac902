#pragma once
// The subcommands of `analyse`; each registers itself and runs from its CLI11 callback.
#include <CLI/CLI.hpp>

namespace ballast::analysis::cli {

void add_compression_command(CLI::App& app);
void add_shear_command(CLI::App& app);
void add_compare_command(CLI::App& app);

}  // namespace ballast::analysis::cli
