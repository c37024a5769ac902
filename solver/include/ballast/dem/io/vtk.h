#pragma once
// VTK legacy files for ParaView: spheres as points (render with the "Point Gaussian" or "Glyph"
// filter scaled by "radius") and walls as quadrilaterals. Numbered files form a series that ParaView
// opens as one time-dependent data set.
#include <filesystem>
#include <string>

#include "ballast/dem/simulation.h"

namespace ballast::dem {

// Writes <directory>/<prefix>_spheres_<index>.vtk and <prefix>_walls_<index>.vtk atomically;
// unbounded walls are drawn as squares covering the spheres. Returns the spheres file.
std::filesystem::path write_vtk(const Simulation& sim, const std::filesystem::path& directory,
                                const std::string& prefix, std::size_t index);

}  // namespace ballast::dem
