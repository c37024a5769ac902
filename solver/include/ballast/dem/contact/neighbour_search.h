#pragma once
// Binned cells and a Verlet list with a skin. A rebuild lists every sphere pair closer than
// R1 + R2 + skin (members of one clump excepted) and every sphere-wall pair with a gap below the
// skin; it is needed only once a sphere or a wall group has moved more than half the skin since
// the last build, because until then no pair outside the list can touch. The new lists carry over
// the history of every pair that was already listed, so a rebuild never changes the physics.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "ballast/dem/contact/pair_list.h"
#include "ballast/dem/contact/wall_geometry.h"
#include "ballast/dem/model/spheres.h"
#include "ballast/dem/model/walls.h"

namespace ballast::dem {

// The pair-constant index for a new pair: (sphere, sphere) or (wall, sphere).
using PairTypeFn = std::function<std::uint32_t(std::uint32_t first, std::uint32_t second)>;

// Where everything stood at the last build; a snapshot stores it so that a restart rebuilds
// exactly when the uninterrupted run would.
struct NeighbourReference {
  std::vector<Vec3> sphere_position;
  std::vector<Vec3> group_displacement;
  std::vector<GroupTurn> group_orientation;
};

struct NeighbourLists {
  PairList spheres;
  PairList walls;
  Incidence incidence;
  NeighbourReference reference;
  std::uint64_t builds = 0;
};

// Largest displacement of a sphere and of a wall group since the last build.
double largest_sphere_displacement(const Spheres& spheres, const NeighbourReference& ref);
double largest_group_displacement(std::span<const WallGroup> groups, const NeighbourReference& ref);

// The two largest of the clumps' displacements since the last build, a clump's being its
// farthest-moved member's (squared or not, as the caller adds them). The lists hold every pair
// within the skin at the build, and two spheres that can touch belong to two clumps, so they have
// closed in by at most first + second, and a sphere and a wall by at most first plus the wall
// group's displacement: the lists stay complete while neither sum exceeds the skin. Twice the
// largest had been the bound: on dem-bench's packing the lists were then built 20 times in 3000
// steps, against 13 now, which made a step 1.03 times as fast (2026-12-24).
struct TwoLargest {
  double first = 0, second = 0;
  void add(double d) {
    if (d > first) {
      second = first;
      first = d;
    } else if (d > second) {
      second = d;
    }
  }
  void add(const TwoLargest& other) {
    add(other.first);
    add(other.second);
  }
};

void rebuild_lists(const Spheres& spheres, std::span<const PlacedWall> walls,
                   std::span<const WallGroup> groups, double skin, const PairTypeFn& sphere_type,
                   const PairTypeFn& wall_type, NeighbourLists& lists);

// Sets spheres.touching and spheres.cost from the contact states (PairList).
void mark_contacts(PairList& spheres);

// The incidence of pairs on spheres from lists that are sorted as PairList requires.
Incidence build_incidence(const PairList& spheres, const PairList& walls, std::size_t sphere_count);

// Sets the sphere pairs' second_slot from the incidence and moves their force and torque_second
// into the by-second order, leaving the list-order slots zero (PairList).
void order_by_second(PairList& spheres, const Incidence& inc);

// Everything derived from the lists and their states: mark_contacts, the incidence, the by-second
// order. After a build and after a snapshot's lists are read.
void index_lists(NeighbourLists& lists, std::size_t sphere_count);

}  // namespace ballast::dem
