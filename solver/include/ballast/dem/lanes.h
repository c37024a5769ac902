#pragma once
// The numbers of one contact or body (double, Eigen vectors) or of several at once (one per SIMD
// lane), behind the same operations, so that a contact law or the rotation step is written once and
// runs both ways. Every operation is the one the scalar code did, in its order (Eigen sums x + y + z
// left to right), and the compiler fuses no multiply-adds (multiply_add fuses where asked): a lane
// gives the bits a scalar run gives.
// Branches become selections: both sides are computed, a mask picks one, lane by lane.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <experimental/simd>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ballast::dem {

// As many doubles as the build's vector unit holds (8 with AVX-512, 2 with the portable SSE2).
using Pack = std::experimental::native_simd<double>;
inline constexpr std::size_t pack_width = Pack::size();

// A 3-vector of packs: lane l of x, y, z is the vector of contact l.
template <class T>
struct V3 {
  T x{}, y{}, z{};
  friend V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
  friend V3 operator*(const T& s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
  friend V3 operator*(const V3& a, const T& s) { return {a.x * s, a.y * s, a.z * s}; }
  friend V3 operator/(const V3& a, const T& s) { return {a.x / s, a.y / s, a.z / s}; }
};

// The vector type of a contact's numbers: Eigen's for one contact, V3 for a pack of them.
template <class T>
using VecOf = std::conditional_t<std::is_same_v<T, double>, Eigen::Vector3d, V3<T>>;
// What a comparison of T gives: bool, or a mask with one flag per lane.
template <class T>
using MaskOf = std::conditional_t<std::is_same_v<T, double>, bool, typename Pack::mask_type>;

// How many contacts (or bodies) a T holds; a T whose lane l is at(l); lane l of a T or of a
// vector of them.
template <class T>
inline constexpr std::size_t lane_count = std::is_same_v<T, double> ? 1 : pack_width;
template <class T, class F>
inline T from_lanes(F&& at) {
  if constexpr (std::is_same_v<T, double>) return at(std::size_t{0});
  else return T([&](auto l) { return static_cast<double>(at(static_cast<std::size_t>(l))); });
}
inline double lane_of(double x, std::size_t) { return x; }
inline double lane_of(const Pack& x, std::size_t l) { return x[l]; }
inline Eigen::Vector3d lane_of(const Eigen::Vector3d& v, std::size_t) { return v; }
inline Eigen::Vector3d lane_of(const V3<Pack>& v, std::size_t l) { return {v.x[l], v.y[l], v.z[l]}; }

template <class T>
inline VecOf<T> zero_vector() {
  if constexpr (std::is_same_v<T, double>) return Eigen::Vector3d::Zero();
  else return {};
}

namespace num {

inline double sqrt(double x) { return std::sqrt(x); }
// GCC 12's AVX-512 square root starts from _mm512_undefined_pd(), which its own -Wuninitialized
// then reports (GCC bug 105593, fixed in GCC 13); the warning is silenced here and only here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
inline Pack sqrt(const Pack& x) { return std::experimental::sqrt(x); }
#pragma GCC diagnostic pop

inline double select(bool m, double a, double b) { return m ? a : b; }
inline Pack select(const Pack::mask_type& m, const Pack& a, const Pack& b) {
  Pack r = b;
  std::experimental::where(m, r) = a;
  return r;
}
inline Eigen::Vector3d select(bool m, const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return m ? a : b; }
inline V3<Pack> select(const Pack::mask_type& m, const V3<Pack>& a, const V3<Pack>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
inline bool select(bool m, bool a, bool b) { return m ? a : b; }
inline Pack::mask_type select(const Pack::mask_type& m, const Pack::mask_type& a, const Pack::mask_type& b) {
  return (m && a) || (!m && b);
}

// std::max(x, 0.0), with its answer for -0: x unless x < 0.
template <class T>
inline T at_least_zero(const T& x) {
  return select(x < 0.0, T(0.0), x);
}

inline double dot(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b); }
template <class T>
inline T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Eigen::Vector3d cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.cross(b); }
template <class T>
inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class V>
inline auto squared_norm(const V& a) {
  return dot(a, a);
}
// a b + c, fused (one rounding) where the build has fused multiply-adds, as Eigen's packet
// operations do; the laws never call it.
inline double multiply_add(double a, double b, double c) {
#ifdef __FMA__
  return std::fma(a, b, c);
#else
  return a * b + c;
#endif
}
inline Pack multiply_add(const Pack& a, const Pack& b, const Pack& c) {
#ifdef __FMA__
  return std::experimental::fma(a, b, c);
#else
  return a * b + c;
#endif
}
inline double max(double a, double b) { return std::max(a, b); }
inline Pack max(const Pack& a, const Pack& b) { return std::experimental::max(a, b); }
// Component k (0: x, 1: y, 2: z) of a vector of either kind.
inline double component(const Eigen::Vector3d& v, int k) { return v[k]; }
template <class T>
inline const T& component(const V3<T>& v, int k) {
  return k == 0 ? v.x : k == 1 ? v.y : v.z;
}

}  // namespace num
}  // namespace ballast::dem
