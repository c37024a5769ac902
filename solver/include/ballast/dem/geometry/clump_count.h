#pragma once

namespace ballast::dem {

// The number of clumps whose solid mass is closest to the specimen's mass (the paper's Sect. 3.3:
// the count follows from the 26 kg weighed in the experiment). Throws std::invalid_argument
// for non-positive inputs.
int clump_count(double specimen_mass, double density, double clump_volume);

}  // namespace ballast::dem
