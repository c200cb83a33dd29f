#pragma once

// The three-point hitch as a machine part (machines.md §3): lift cylinders that carry the
// implement's weight through the hitch ratio i_h (cylinder force m_impl·g·i_h, rod speed ż/i_h).

#include "machines/parts/cylinder.h"
#include "machines/parts/geometry.h"

#include <vector>

namespace lpg::parts {

struct HitchParams : CylinderBore {
    double i_h = 4; //!< hitch ratio: cylinder force / generalised force m_impl·g [-]
    HitchParams() { n = 2; }
};

ParamSpec hitchRatioSpec();
CylinderText hitchText();

template <class P, auto M>
std::vector<ParamBinding<P>> hitchBindings() {
    std::vector<ParamBinding<P>> b{LPG_PART_NUMBER(P, M, i_h, hitchRatioSpec())};
    append(b, boreBindings<P, M>(hitchText()));
    return b;
}

//! The lift cylinders at implement mass m [kg] and hitch speed ż [m/s]: F = m·g·i_h, v = ż/i_h,
//! P = m·g·ż.
inline CylinderSample hitchSample(const HitchParams& h, const CylinderAreas& areas, double m,
                                  double zd, double p_back) {
    return cylinderSampleOfForce(m * kG * h.i_h, zd / h.i_h, m * kG * zd, areas, p_back);
}

} // namespace lpg::parts
