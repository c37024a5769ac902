#pragma once
// The loading frame as a spring in series with the specimen. The position sensors ride on the frame,
// so under force control they read the specimen's compression plus the frame's deflection
// compliance x force: the same force acts on both. Quasi-static, exact for any specimen.
#include "ballast/recording.h"

namespace ballast::dem {

// vertical_path += compliance x (normal_force - its first sample): the recording's paths start at
// zero, and so does the deflection added to them. Throws SchemaError when a channel is missing.
void add_frame_deflection(Recording& r, double compliance);

}  // namespace ballast::dem
