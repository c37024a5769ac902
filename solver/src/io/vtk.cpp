#include "ballast/dem/io/vtk.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ballast/atomic_file.h"

namespace ballast::dem {
namespace {

std::string numbered(const std::string& prefix, const char* what, std::size_t index) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06zu", index);
  return prefix + "_" + what + "_" + digits + ".vtk";
}

void write_spheres(const Simulation& sim, std::ostream& o) {
  const Spheres& s = sim.spheres();
  o << "# vtk DataFile Version 3.0\nspheres at t = " << sim.time() << " s\nASCII\nDATASET POLYDATA\n";
  o << "POINTS " << s.size() << " double\n";
  for (const Vec3& x : s.position) o << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  o << "VERTICES " << s.size() << ' ' << 2 * s.size() << '\n';
  for (std::size_t k = 0; k < s.size(); ++k) o << "1 " << k << '\n';
  o << "POINT_DATA " << s.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (double r : s.radius) o << r << '\n';
  o << "SCALARS clump int 1\nLOOKUP_TABLE default\n";
  for (auto c : s.clump) o << c << '\n';
  o << "SCALARS material int 1\nLOOKUP_TABLE default\n";
  for (auto m : s.material) o << m << '\n';
  o << "VECTORS velocity double\n";
  for (const Vec3& v : s.velocity) o << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  o << "VECTORS angular_velocity double\n";
  for (const Vec3& w : s.angular_velocity) o << w.x() << ' ' << w.y() << ' ' << w.z() << '\n';
}

void write_walls(const Simulation& sim, std::ostream& o) {
  const Spheres& s = sim.spheres();
  double cover = 1.0;  // m, half side of an unbounded wall's square
  if (s.size() > 0) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (const Vec3& x : s.position) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    cover = std::max(hi.x() - lo.x(), std::max(hi.y() - lo.y(), hi.z() - lo.z())) + 0.05;
  }
  const auto walls = sim.walls();
  o << "# vtk DataFile Version 3.0\nwalls at t = " << sim.time() << " s\nASCII\nDATASET POLYDATA\n";
  o << "POINTS " << 4 * walls.size() << " double\n";
  for (const Wall& w : walls) {
    const Vec3 c = current_centre(w, sim.wall_group(w.group));
    const double hu = std::isfinite(w.half_u) ? w.half_u : cover, hv = std::isfinite(w.half_v) ? w.half_v : cover;
    for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const Vec3 p = c + a * hu * w.u + b * hv * w.v;
      o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
  }
  o << "POLYGONS " << walls.size() << ' ' << 5 * walls.size() << '\n';
  for (std::size_t k = 0; k < walls.size(); ++k)
    o << "4 " << 4 * k << ' ' << 4 * k + 1 << ' ' << 4 * k + 2 << ' ' << 4 * k + 3 << '\n';
  o << "CELL_DATA " << walls.size() << "\nSCALARS group int 1\nLOOKUP_TABLE default\n";
  for (const Wall& w : walls) o << w.group << '\n';
  o << "NORMALS normal double\n";
  for (const Wall& w : walls) o << w.normal.x() << ' ' << w.normal.y() << ' ' << w.normal.z() << '\n';
}

void write_file(const std::filesystem::path& path, void (*body)(const Simulation&, std::ostream&),
                const Simulation& sim) {
  std::ostringstream text;
  text << std::setprecision(std::numeric_limits<double>::max_digits10);
  body(sim, text);
  write_text_atomically(path, text.str());
}

}  // namespace

std::filesystem::path write_vtk(const Simulation& sim, const std::filesystem::path& directory,
                                const std::string& prefix, std::size_t index) {
  std::filesystem::create_directories(directory);
  const auto spheres = directory / numbered(prefix, "spheres", index);
  write_file(spheres, write_spheres, sim);
  write_file(directory / numbered(prefix, "walls", index), write_walls, sim);
  return spheres;
}

}  // namespace ballast::dem
