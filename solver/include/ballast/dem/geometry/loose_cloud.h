#pragma once
// The loose cloud a specimen settles from: clumps on a jittered lattice above the box, each turned
// uniformly at random, far enough apart that their enclosing spheres cannot meet.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ballast/dem/geometry/clump_template.h"

namespace ballast::dem {

struct ClumpPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                   // m, centre of mass, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();      // body to world
};

struct CloudRegion {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, footprint every clump stays inside
  double z_min = 0;                                   // m, no clump reaches below
  double clearance = 0.05;  // free space between neighbouring enclosing spheres, in enclosing radii
};

// Fills whole layers from the bottom, the last one at randomly chosen sites; a cloud that threads
// will share comes in order of x (see loose_cloud.cpp). The same seed gives the same cloud. Throws
// std::invalid_argument if not one enclosing sphere fits the footprint.
std::vector<ClumpPose> loose_cloud(const ClumpTemplate& clump, int count, const CloudRegion& region,
                                   std::uint64_t seed);

// World-frame sphere centres of a posed clump, in template order. Inline, so that the engine's
// library can place clumps without linking this CGAL-bound one.
inline std::vector<Eigen::Vector3d> sphere_centres(const ClumpTemplate& clump, const ClumpPose& pose) {
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(clump.centres.size());
  for (const Eigen::Vector3d& c : clump.centres) centres.push_back(pose.position + pose.orientation * c);
  return centres;
}

}  // namespace ballast::dem
