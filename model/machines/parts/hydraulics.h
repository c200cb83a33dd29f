#pragma once

// The hydraulic limits every machine with cylinders has: the back pressure held in the filling
// chamber while a load drives the actuator (model.md §4.3) and the relief pressure the plan
// check warns above.

#include "machines/parts/binding.h"

#include <vector>

namespace lpg::parts {

struct HydraulicLimits {
    double p_back_bar = 2.5; //!< pressure held while a load lowers itself [bar]
    double p_max_bar = 0;    //!< relief pressure, plan-check limit [bar], 0 = none
    double p_back() const { return p_back_bar * 1e5; } //!< [Pa]
    double p_max() const { return p_max_bar * 1e5; }   //!< [Pa]
};

ParamSpec backPressureSpec();
ParamSpec reliefPressureSpec();

//! p_back_bar, p_max_bar of the HydraulicLimits at member M.
template <class P, auto M>
std::vector<ParamBinding<P>> hydraulicLimitBindings() {
    return {LPG_PART_NUMBER(P, M, p_back_bar, backPressureSpec()),
            LPG_PART_NUMBER(P, M, p_max_bar, reliefPressureSpec())};
}

} // namespace lpg::parts
