#pragma once
// Rolling resistance, the law modifier "rolling_resistance": the elastic-plastic spring-dashpot
// model without its dashpot (Ai, Chen, Rotter & Ooi 2011, Powder Technol. 206:269, "model C" with
// eta_r = 0; Iwashita & Oda 1998). Every contact carries a rolling moment M on body 1 (body 2 gets
// -M), a spring on the relative rotation of the two bodies in the contact's tangent plane:
//   M += -k_r (w1 - w2)_t dt,   k_r = stiffness_factor mu_r^2 R^2 k_n,   |M| <= mu_r R F_n,
// R the contact's equivalent radius at creation (the sphere's for a wall), k_n the law's normal
// stiffness in this step, F_n its normal force. At the cap a body rolls against the constant moment
// mu_r R F_n: a sphere rolling on a plane decelerates at (5/7) mu_r g. The moment is kept in the
// contact's history, carried into each step's tangent plane by dropping its normal part, and is lost
// when the contact ends. Stiffness factor 2.25 is Ai et al.'s choice: a lone sphere's rolling
// frequency is then sqrt(5.6) mu_r times its normal one, so up to mu_r = 0.4 the time step needs no
// change (a clump turns slower still, its inertia being larger).
#include "ballast/dem/contact_law.h"

namespace ballast::dem {

struct RollingParams {
  double coefficient = 0;          // mu_r, 1, in [0, 0.4]
  double stiffness_factor = 2.25;  // 1, in [0.01, 2.25]
};

// Options {"coefficient": number, "stiffness_factor": number}; throws ConfigError naming `where`.
RollingParams parse_rolling(const nlohmann::json& j, const std::string& where);

// The moment on body 1 after one step: `previous` carried into the tangent plane of `normal`, the
// spring's increment for the relative angular velocity w1 - w2 over dt, then the cap.
Vec3 rolling_moment(const Vec3& previous, const Vec3& normal, const Vec3& relative_angular_velocity, double kn,
                    double radius, double normal_force, double dt, const RollingParams& p);

}  // namespace ballast::dem
