#include "machines/parts/events.h"

#include "core/numberformat.h"
#include "core/simd.h"
#include "core/text.h"

namespace lpg::parts {

EvalEvent vanishedArmEvent(const char* actuator, double time_s, double arm_m, std::size_t count) {
    EvalEvent e;
    e.severity = Severity::Error;
    e.code = "mechanics.moment_arm";
    e.actuator = actuator;
    e.time_s = time_s;
    e.value = arm_m;
    e.count = count;
    e.text = substitute(translate("Mechanics",
                                  "the %1 cylinder's moment arm vanishes (%2 m): the cylinder "
                                  "line passes through its joint and the force would be infinite"),
                        {actuator, formatRounded(arm_m, 3)});
    return e;
}

void VanishedArm::report(const SampleBlock& b) const {
    if (b.events && count > 0)
        b.events->push_back(vanishedArmEvent(actuator, b.time[first], value, count));
}

void reportVanishedArms(const SampleBlock& b, const double* arm, const char* actuator) {
    if (!b.events)
        return;
    const std::size_t count = simd::countBelowAbs(arm, b.size, kMinArm);
    if (count == 0)
        return;
    std::size_t first = 0;
    while (first + 1 < b.size && std::fabs(arm[first]) >= kMinArm)
        ++first;
    b.events->push_back(vanishedArmEvent(actuator, b.time[first], arm[first], count));
}

void reportQuasiStaticOnly(const SampleBlock& b, std::string_view machineName) {
    if (!b.events || b.first != 0 || b.size == 0)
        return;
    EvalEvent e;
    e.severity = Severity::Warning;
    e.code = "mechanics.dynamics";
    e.time_s = b.time[0];
    e.text = substitute(translate("Mechanics", "\"dynamics\": \"rigid_body\" is not available for "
                                               "the %1; its joint torques are quasi-static"),
                        {machineName});
    b.events->push_back(std::move(e));
}

} // namespace lpg::parts
