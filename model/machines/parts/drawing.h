#pragma once

// Helpers of the machines' pose drawings (PoseDrawing): the state of a DOF with a fallback, a
// view's shape list, the rotation of the top view by the swing angle.

#include "machines/pose.h"

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lpg::parts {

//! q[dof] if the state holds it, else `fallback` [SI].
inline double stateOf(std::span<const double> q, int dof, double fallback) {
    return q.size() > static_cast<std::size_t>(dof) ? q[static_cast<std::size_t>(dof)] : fallback;
}

//! Appends shapes to one view (side or top) of a drawing.
struct Shapes {
    std::vector<PoseShape>& view;
    void operator()(ShapeKind kind, std::string actuator, std::vector<Point2> points,
                    double size = 0, std::string label = {}) const {
        view.push_back({kind, std::move(actuator), std::move(points), size, std::move(label)});
    }
};

//! A point of the top view turned by the swing angle ψ about the slew axis.
struct Rotation {
    double c = 1, s = 0;
    explicit Rotation(double psi)
        : c(std::cos(psi))
        , s(std::sin(psi)) {}
    Point2 operator()(double x, double y) const { return {x * c - y * s, x * s + y * c}; }
};

} // namespace lpg::parts
