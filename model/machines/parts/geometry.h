#pragma once

// Planar geometry and the physical constants every machine shares (model.md, machines.md S2):
// vectors in the side view, unit vectors of a link, the moment of a force about a joint.

#include "machines/pose.h"

#include <cmath>
#include <numbers>

namespace lpg {
inline Point2 operator+(Point2 a, Point2 b) {
    return {a.x + b.x, a.y + b.y};
}
inline Point2 operator-(Point2 a, Point2 b) {
    return {a.x - b.x, a.y - b.y};
}
inline Point2 operator*(double s, Point2 a) {
    return {s * a.x, s * a.y};
}
} // namespace lpg

namespace lpg::parts {

constexpr double kG = 9.81;     //!< gravity [m/s²] (model.md: g = 9.81)
constexpr double kRhoAir = 1.2; //!< air density [kg/m³] (model.md §4.5)
constexpr double kDeg = std::numbers::pi / 180;

//! A planar vector in the side view [m | m/s | N]: the pose drawing's point type, so that the
//! mechanics and the drawing share one geometry.
using Vec2 = Point2;

//! z component of a × b.
inline double cross(Vec2 a, Vec2 b) {
    return a.x * b.y - a.y * b.x;
}
//! u(α) = (cos α, sin α).
inline Vec2 u(double a) {
    return {std::cos(a), std::sin(a)};
}
//! n(α) = (−sin α, cos α): the velocity direction of a point on a link at angle α.
inline Vec2 n(double a) {
    return {-std::sin(a), std::cos(a)};
}

//! S2: moment about joint J of a force F acting at the tool point T,
//! M_J = (x_T − x_J)·F_y − (y_T − y_J)·F_x.
inline double forceMoment(Vec2 T, Vec2 J, Vec2 F) {
    return cross(T - J, F);
}

//! sgn(x) with sgn(0) = 0.
inline double signum(double x) {
    return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0);
}

} // namespace lpg::parts
