#include "ballast/dem/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ballast/dem/control/tilt_seat.h"
#include "ballast/dem/integrate/numerical_damping.h"
#include "ballast/dem/integrate/rigid_rotation.h"
#include "ballast/dem/law_registry.h"
#include "ballast/dem/model/rigid_shape.h"
#include "ballast/dem/parallel.h"

namespace ballast::dem {

Simulation::Simulation(const std::string& law, const nlohmann::json& law_options)
    : law_name_(law), law_options_(law_options), law_(make_force_loop(law, law_options, "contact law")) {}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

CombineFn Simulation::combiner() const {
  const ForceLoop* law = law_.get();
  return [law](const Material& a, const Material& b, double r0) { return law->combine(a, b, r0); };
}

std::uint32_t Simulation::add_material(const Material& m) {
  for (const Material& existing : materials_)
    if (existing.name == m.name) throw std::invalid_argument("material '" + m.name + "' is defined twice");
  materials_.push_back(m);
  return static_cast<std::uint32_t>(materials_.size() - 1);
}

void Simulation::set_material(std::uint32_t id, const Material& m) {
  materials_.at(id) = m;
  table_.recombine(materials_, combiner());
}

std::uint32_t Simulation::material_id(const std::string& name) const {
  for (std::size_t k = 0; k < materials_.size(); ++k)
    if (materials_[k].name == name) return static_cast<std::uint32_t>(k);
  throw std::out_of_range("no material named '" + name + "'");
}

std::uint32_t Simulation::add_sphere(const Vec3& centre, double radius, std::uint32_t material,
                                     const BodyMotion& motion) {
  const double r[] = {radius};
  return add_clump(std::span<const Vec3>(&centre, 1), r, material, motion);
}

std::uint32_t Simulation::add_clump(std::span<const Vec3> centres, std::span<const double> radii,
                                    std::uint32_t material, const BodyMotion& motion) {
  if (material >= materials_.size()) throw std::out_of_range("add_clump: no material " + std::to_string(material));
  const RigidShape shape = rigid_shape(centres, radii, materials_[material].density);
  const auto id = static_cast<std::uint32_t>(clumps_.size());
  Quat q(shape.principal_axes);
  q.normalize();
  clumps_.position.push_back(shape.centre_of_mass);
  clumps_.velocity.push_back(motion.velocity);
  clumps_.orientation.push_back(q);
  clumps_.principal_inertia.push_back(shape.principal_inertia);
  clumps_.inverse_inertia.push_back(shape.principal_inertia.cwiseInverse());
  clumps_.mass.push_back(shape.mass);
  clumps_.first_sphere.push_back(static_cast<std::uint32_t>(spheres_.size()));
  clumps_.sphere_count.push_back(static_cast<std::uint32_t>(centres.size()));
  clumps_.dynamic.push_back(motion.dynamic ? 1 : 0);
  clumps_.force.push_back(Vec3::Zero());
  clumps_.torque.push_back(Vec3::Zero());
  clumps_.angular_momentum.push_back(Vec3::Zero());
  clumps_.angular_velocity.push_back(Vec3::Zero());
  for (std::size_t k = 0; k < centres.size(); ++k) {
    spheres_.position.push_back(centres[k]);
    spheres_.velocity.push_back(Vec3::Zero());
    spheres_.angular_velocity.push_back(Vec3::Zero());
    spheres_.radius.push_back(radii[k]);
    spheres_.inverse_mass.push_back(0.0);
    spheres_.clump.push_back(id);
    spheres_.material.push_back(material);
    spheres_.body_offset.push_back(shape.body_offsets[k]);
  }
  set_dynamic(id, motion.dynamic);
  set_angular_velocity(id, motion.angular_velocity);
  lists_dirty_ = true;
  return id;
}

namespace {

// Rewrites the member spheres of clumps c0, c0 + 1, ..., one per lane of T (a double: clump c0
// alone), from their rigid-body state and rotation matrices (row-major), and returns each lane's
// largest squared displacement of a member from `reference` (where the lists were built) if given.
// The rotation and angular velocity come in lanes rather than back from memory: a vector load of
// numbers just stored one by one waits until all of them have reached the cache.
// flatten: GCC otherwise leaves the pack operations as calls.
template <class T>
[[gnu::flatten]] T place_members(const Clumps& c, std::size_t c0, const T (&rot)[9], const VecOf<T>& omega,
                                 Spheres& s, const std::vector<Vec3>* reference) {
  constexpr std::size_t N = lane_count<T>;
  const auto vector_of = [](const std::vector<Vec3>& a, const std::uint32_t* at) -> VecOf<T> {
    if constexpr (N == 1) return a[at[0]];
    else return detail::gather(a.data(), at);
  };
  std::uint32_t body[N], count[N];
  for (std::size_t l = 0; l < N; ++l) {
    body[l] = static_cast<std::uint32_t>(c0 + l);
    count[l] = c.sphere_count[c0 + l];
  }
  const VecOf<T> x = vector_of(c.position, body), v = vector_of(c.velocity, body);
  T drift2(0.0);
  const std::uint32_t most = *std::max_element(count, count + N);
  for (std::uint32_t m = 0; m < most; ++m) {
    std::uint32_t sphere[N];
    // Every clump has a member; a lane past its clump's count repeats the last one and writes nothing.
    for (std::size_t l = 0; l < N; ++l) sphere[l] = c.first_sphere[c0 + l] + std::min(m, count[l] - 1);
    const VecOf<T> b = vector_of(s.body_offset, sphere);
    // R b with Eigen's operations for a 3x3 matrix times a vector, which the engine used before and
    // whose numbers it keeps (read off GCC 12's code for Eigen 3.4): rows 0 and 1 accumulated
    // column by column with multiply-adds (fused where the build has them), row 2 a plain sum from
    // the last column.
    const auto packet_row = [&](int r) {
      return num::multiply_add(T(rot[3 * r + 2]), num::component(b, 2),
                               num::multiply_add(T(rot[3 * r + 1]), num::component(b, 1), T(rot[3 * r] * num::component(b, 0))));
    };
    const T last_row = rot[8] * num::component(b, 2) + rot[7] * num::component(b, 1) + rot[6] * num::component(b, 0);
    const VecOf<T> arm{packet_row(0), packet_row(1), last_row};
    const VecOf<T> position = x + arm, velocity = v + num::cross(omega, arm);
    for (std::size_t l = 0; l < N; ++l) {
      if (m >= count[l]) continue;
      s.position[sphere[l]] = lane_of(position, l);
      s.velocity[sphere[l]] = lane_of(velocity, l);
      s.angular_velocity[sphere[l]] = lane_of(omega, l);
    }
    if (reference) drift2 = num::max(drift2, num::squared_norm(VecOf<T>(position - vector_of(*reference, sphere))));
  }
  return drift2;
}

void place_members(const Clumps& c, std::uint32_t id, Spheres& s) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rot = c.orientation[id].toRotationMatrix();
  double r[9];
  std::copy(rot.data(), rot.data() + 9, r);
  place_members<double>(c, id, r, c.angular_velocity[id], s, nullptr);
}

}  // namespace

void Simulation::set_velocity(std::uint32_t clump, const Vec3& v) {
  clumps_.velocity.at(clump) = v;
  place_members(clumps_, clump, spheres_);
}

void Simulation::set_angular_velocity(std::uint32_t clump, const Vec3& w) {
  const Eigen::Matrix3d rot = clumps_.orientation.at(clump).toRotationMatrix();
  clumps_.angular_momentum[clump] = rot * clumps_.principal_inertia[clump].cwiseProduct(rot.transpose() * w);
  clumps_.angular_velocity[clump] = w;
  place_members(clumps_, clump, spheres_);
}

void Simulation::set_dynamic(std::uint32_t clump, bool dynamic) {
  clumps_.dynamic.at(clump) = dynamic ? 1 : 0;
  const double inverse = dynamic ? 1.0 / clumps_.mass[clump] : 0.0;
  const std::uint32_t end = clumps_.first_sphere[clump] + clumps_.sphere_count[clump];
  for (std::uint32_t m = clumps_.first_sphere[clump]; m < end; ++m) spheres_.inverse_mass[m] = inverse;
}

std::uint32_t Simulation::add_wall_group(const std::string& name) {
  for (const WallGroup& g : groups_)
    if (g.name == name) throw std::invalid_argument("wall group '" + name + "' exists already");
  WallGroup g;
  g.name = name;
  groups_.push_back(std::move(g));
  lists_dirty_ = true;
  return static_cast<std::uint32_t>(groups_.size() - 1);
}

std::uint32_t Simulation::wall_group_id(const std::string& name) const {
  for (std::size_t g = 0; g < groups_.size(); ++g)
    if (groups_[g].name == name) return static_cast<std::uint32_t>(g);
  throw std::out_of_range("no wall group named '" + name + "'");
}

std::uint32_t Simulation::add_wall(const Wall& wall) {
  if (wall.group >= groups_.size()) throw std::out_of_range("add_wall: no wall group " + std::to_string(wall.group));
  if (wall.material >= materials_.size()) throw std::out_of_range("add_wall: no material " + std::to_string(wall.material));
  Wall w = wall;
  w.normal.normalize();
  w.u.normalize();
  w.v.normalize();
  if (std::abs(w.normal.dot(w.u)) > 1e-9 || std::abs(w.normal.dot(w.v)) > 1e-9 || std::abs(w.u.dot(w.v)) > 1e-9)
    throw std::invalid_argument("add_wall: normal, u and v must be mutually perpendicular");
  if (!(w.half_u > 0) || !(w.half_v > 0)) throw std::invalid_argument("add_wall: half extents must be > 0");
  walls_.push_back(w);
  lists_dirty_ = true;
  return static_cast<std::uint32_t>(walls_.size() - 1);
}

void Simulation::set_tilt_seat(std::uint32_t group, const TiltSeat& seat) {
  WallGroup& g = groups_.at(group);
  TiltSeat s = seat;
  s.axis.normalize();
  validate(s);
  s.reach = 0;
  for (const Wall& w : walls_) {
    if (w.group != group) continue;
    if (!std::isfinite(w.half_u) || !std::isfinite(w.half_v))
      throw std::invalid_argument("set_tilt_seat: group '" + g.name + "' has an unbounded wall");
    s.reach = std::max(s.reach, (w.centre - s.pivot).norm() + std::hypot(w.half_u, w.half_v));
  }
  g.seat = s;
  lists_dirty_ = true;
}

void Simulation::set_driver(std::uint32_t group, std::shared_ptr<WallDriver> driver) {
  WallGroup& g = groups_.at(group);
  g.driver = std::move(driver);
  if (g.driver && !g.saved_driver_state.empty()) {
    g.driver->load(g.saved_driver_state);
    g.saved_driver_state = nlohmann::json();
  }
}

StableStep Simulation::stable_time_step() const {
  StableStep best;
  best.limit = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < spheres_.size(); ++k) {
    const double t = rayleigh_time_step(spheres_.radius[k], materials_[spheres_.material[k]]);
    if (t < best.limit) {
      best.limit = t;
      best.sphere = k;
    }
  }
  if (spheres_.size() > 0) {
    std::ostringstream why;
    why << "Rayleigh step of sphere " << best.sphere << " (r = " << spheres_.radius[best.sphere] << " m, "
        << materials_[spheres_.material[best.sphere]].name << ")";
    best.why = why.str();
  }
  return best;
}

void Simulation::set_time_step(double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("time step must be a positive number of seconds");
  const StableStep limit = stable_time_step();
  if (dt > limit.limit) {
    std::ostringstream msg;
    msg << "time step " << dt << " s exceeds the stable limit " << limit.limit << " s (" << limit.why << ")";
    throw std::invalid_argument(msg.str());
  }
  dt_ = dt;
}

void Simulation::set_numerical_damping(double lambda, bool damp_gravity) {
  if (!(lambda >= 0 && lambda < 1)) throw std::invalid_argument("numerical damping must lie in [0, 1)");
  damping_ = lambda;
  damp_gravity_ = damp_gravity;
}

void Simulation::set_skin(double skin) {
  if (!(skin >= 0)) throw std::invalid_argument("skin must be >= 0");
  skin_ = skin;
  lists_dirty_ = true;
}

double Simulation::skin() const {
  if (skin_ > 0 || spheres_.size() == 0) return skin_;
  return 0.1 * *std::min_element(spheres_.radius.begin(), spheres_.radius.end());
}

std::vector<PlacedWall> Simulation::placed_walls() const {
  std::vector<PlacedWall> placed;
  placed.reserve(walls_.size());
  for (const Wall& w : walls_) {
    const WallGroup& g = groups_[w.group];
    if (!g.seat) {
      placed.push_back({current_centre(w, g), w.normal, w.u, w.v, w.half_u, w.half_v, g.velocity, w.material});
      continue;
    }
    const Eigen::Matrix3d turn = g.orientation.toRotationMatrix();
    const Vec3 arm = turn * (w.centre - g.seat->pivot);
    placed.push_back({g.seat->pivot + g.displacement + arm, turn * w.normal, turn * w.u, turn * w.v, w.half_u,
                      w.half_v, g.velocity + g.angular_velocity.cross(arm), w.material, g.angular_velocity});
  }
  return placed;
}

std::uint32_t Simulation::sphere_pair_type(std::uint32_t i, std::uint32_t j) {
  return table_.type(spheres_.material[i], spheres_.material[j],
                     sphere_pair_radius(spheres_.radius[i], spheres_.radius[j]), materials_, combiner());
}

std::uint32_t Simulation::wall_pair_type(std::uint32_t w, std::uint32_t s) {
  return table_.type(walls_[w].material, spheres_.material[s], wall_pair_radius(spheres_.radius[s]), materials_,
                     combiner());
}

void Simulation::rebuild() {
  const std::vector<PlacedWall> placed = placed_walls();
  rebuild_lists(
      spheres_, placed, groups_, skin(), [this](std::uint32_t i, std::uint32_t j) { return sphere_pair_type(i, j); },
      [this](std::uint32_t w, std::uint32_t s) { return wall_pair_type(w, s); }, lists_);
  lists_dirty_ = false;
  drift_ = {};
}

void Simulation::sum_wall_groups(std::span<const PlacedWall> placed) {
  for (WallGroup& g : groups_) {
    g.force.setZero();
    g.stiffness = 0;
    g.contacts = 0;
    g.moment.setZero();
    g.rotational_stiffness = 0;
  }
  const PairList& pl = lists_.walls;
  for (std::size_t p = 0; p < pl.size(); ++p) {
    if (!in_contact(pl.state[p])) continue;
    WallGroup& g = groups_[walls_[pl.first[p]].group];
    g.force += pl.force[p];
    g.stiffness += pl.normal_stiffness[p];
    if (pl.normal_force[p] > 0) ++g.contacts;
    if (!g.seat) continue;
    const std::uint32_t k = pl.second[p];
    const WallGap gap = wall_gap(placed[pl.first[p]], spheres_.position[k], spheres_.radius[k]);
    const Vec3 arm = spheres_.position[k] - gap.distance * gap.normal - (g.seat->pivot + g.displacement);
    const Vec3 lever = arm.cross(gap.normal);
    g.moment += arm.cross(pl.force[p]);
    g.rotational_stiffness += 0.5 * pl.normal_stiffness[p] * (lever - g.seat->axis.dot(lever) * g.seat->axis).squaredNorm();
  }
}

void Simulation::drive_walls() {
  for (WallGroup& g : groups_) {
    if (g.driver) g.velocity = g.driver->velocity(g, time_, dt_);
    if (g.seat) g.angular_velocity = tilt_rate(g, dt_);
  }
}

void Simulation::move_walls() {
  for (WallGroup& g : groups_) {
    g.displacement += dt_ * g.velocity;
    if (!g.seat) continue;
    const double angle = g.angular_velocity.norm() * dt_;
    if (angle > 0)
      g.orientation = (GroupTurn(Eigen::AngleAxisd(angle, g.angular_velocity.normalized())) * g.orientation).normalized();
  }
}

void Simulation::integrate() {
  const PairList& sp = lists_.spheres;
  const PairList& wp = lists_.walls;
  const Incidence& inc = lists_.incidence;
  const double dt = dt_, lambda = damping_;
  const Vec3 g = gravity_;
  const bool damp_gravity = damp_gravity_;
  constexpr std::size_t batch = pack_width;  // clumps turned and placed together
  const std::size_t n = clumps_.size();
  const auto chunks = static_cast<std::ptrdiff_t>((n + batch - 1) / batch);
  const std::ptrdiff_t threshold = (parallel_thresholds().bodies + batch - 1) / batch;
  const std::vector<Vec3>& reference = lists_.reference.sphere_position;
  TwoLargest drift2;
  for_balanced_shares(chunks, chunks >= threshold, integrate_balance_, [&](std::ptrdiff_t first, std::ptrdiff_t last) {
    TwoLargest share_drift2;
    for (std::ptrdiff_t chunk = first; chunk < last; ++chunk) {
      const std::size_t c0 = static_cast<std::size_t>(chunk) * batch, c1 = std::min(n, c0 + batch);
      bool all_dynamic = true;
      for (std::size_t c = c0; c < c1; ++c) {
        const Vec3& x0 = clumps_.position[c];
        Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
        const std::uint32_t end = clumps_.first_sphere[c] + clumps_.sphere_count[c];
        for (std::uint32_t s = clumps_.first_sphere[c]; s < end; ++s) {
          // Zero plus the row sums, as a sum from zero: the row of a sphere without pairs as first is
          // zero (PairList::row_force), and adding it costs less than the unpredictable branch around it.
          Vec3 f = Vec3::Zero() + sp.row_force[s], t = Vec3::Zero() + sp.row_torque[s];
          for (std::uint32_t q = inc.second_begin[s]; q < inc.second_begin[s + 1]; ++q) {
            f -= sp.force_by_second[q];
            t += sp.torque_by_second[q];
          }
          for (std::uint32_t p = inc.wall_begin[s]; p < inc.wall_begin[s + 1]; ++p) {
            f -= wp.force[p];
            t += wp.torque_second[p];
          }
          force += f;
          torque += t + (spheres_.position[s] - x0).cross(f);
        }
        const double mass = clumps_.mass[c];
        clumps_.force[c] = force + mass * g;
        clumps_.torque[c] = torque;
        if (!clumps_.dynamic[c]) {
          all_dynamic = false;
          continue;
        }
        Vec3 a = damp_gravity ? Vec3(force / mass + g) : Vec3(force / mass);
        if (lambda > 0) damp_acceleration(a, clumps_.velocity[c], dt, lambda);
        if (!damp_gravity) a += g;
        clumps_.velocity[c] += dt * a;
        if (lambda > 0) damp_torque(torque, clumps_.angular_velocity[c], lambda);
        clumps_.angular_momentum[c] += dt * torque;
      }
      for (std::size_t c = c0; c < c1; ++c) clumps_.position[c] += dt * clumps_.velocity[c];
      if (all_dynamic && c1 - c0 == batch) {
        const detail::FreeStep<Pack> turned = free_rotation<Pack>(clumps_, c0, dt);
        const V3<Pack> omega{turned.angular_velocity[0], turned.angular_velocity[1], turned.angular_velocity[2]};
        const Pack drift = place_members<Pack>(clumps_, c0, turned.rotation, omega, spheres_, &reference);
        for (std::size_t l = 0; l < pack_width; ++l) share_drift2.add(drift[l]);
        continue;
      }
      for (std::size_t c = c0; c < c1; ++c) {
        double rot[9];
        if (clumps_.dynamic[c]) {
          const detail::FreeStep<double> turned = free_rotation<double>(clumps_, c, dt);
          std::copy(turned.rotation, turned.rotation + 9, rot);
        } else {
          kinematic_rotation(clumps_.orientation[c], clumps_.angular_velocity[c], dt);
          Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> as_matrix(rot);
          as_matrix = clumps_.orientation[c].toRotationMatrix();
        }
        share_drift2.add(place_members<double>(clumps_, c, rot, clumps_.angular_velocity[c], spheres_, &reference));
      }
    }
#pragma omp critical(ballast_drift)
    drift2.add(share_drift2);
  });
  drift_ = {std::sqrt(drift2.first), std::sqrt(drift2.second)};
}

void Simulation::step() {
  if (!(dt_ > 0)) throw std::logic_error("Simulation::step: set a time step first");
  if (!lists_dirty_ && drift_.first < 0) {
    const double d = largest_sphere_displacement(spheres_, lists_.reference);
    drift_ = {d, d};
  }
  if (lists_dirty_ || drift_.first + drift_.second > skin() ||
      drift_.first + largest_group_displacement(groups_, lists_.reference) > skin())
    rebuild();
  const std::vector<PlacedWall> placed = placed_walls();
  const ForceContext ctx{spheres_, placed, table_.constants(), dt_};
  law_->sphere_pairs(ctx, lists_.spheres);
  law_->wall_pairs(ctx, lists_.walls);
  sum_wall_groups(placed);
  drive_walls();
  if (after_forces_) after_forces_(*this);
  integrate();
  move_walls();
  time_ += dt_;
  ++steps_;
}

void Simulation::run(std::uint64_t steps) {
  for (std::uint64_t k = 0; k < steps; ++k) step();
}

ContactStatistics Simulation::contact_statistics() const {
  ContactStatistics st;
  std::size_t yielding = 0, sliding = 0;
  double force = 0;
  for (const PairList* pl : {&lists_.spheres, &lists_.walls}) {
    for (std::size_t p = 0; p < pl->size(); ++p) {
      const ContactState& s = pl->state[p];
      if (!in_contact(s)) continue;
      ++st.contacts;
      if (pl == &lists_.spheres) ++st.sphere_contacts;
      yielding += s.yielding;
      sliding += s.sliding;
      force += pl->normal_force[p];
    }
  }
  if (st.contacts > 0) {
    const auto n = static_cast<double>(st.contacts);
    st.yielding_ratio = static_cast<double>(yielding) / n;
    st.sliding_ratio = static_cast<double>(sliding) / n;
    st.mean_normal_force = force / n;
  }
  return st;
}

double Simulation::kinetic_energy() const {
  double e = 0;
  for (std::size_t c = 0; c < clumps_.size(); ++c) {
    if (!clumps_.dynamic[c]) continue;
    e += 0.5 * clumps_.mass[c] * clumps_.velocity[c].squaredNorm();
    e += 0.5 * clumps_.angular_momentum[c].dot(clumps_.angular_velocity[c]);
  }
  return e;
}

}  // namespace ballast::dem
