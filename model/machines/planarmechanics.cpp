#include "machines/planarmechanics.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "machines/machine.h"
#include "plan/plan.h"

namespace lpg::planar {

void VanishedArm::report(const SampleBlock& b) const {
    if (b.events && count > 0)
        b.events->push_back(vanishedArmEvent(actuator, b.time[first], value, count));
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

void machineError(const Machine& m, Messages& out, const std::string& key,
                  const std::string& text) {
    std::string field = "machine.";
    field.append(key);
    out.add(
        {Severity::Error,
         substitute(translate("Machine", "machine %1: %2"), {m.name.empty() ? m.id : m.name, text}),
         -1, field, std::nullopt, "machine.range"});
}

namespace {

void checkRod(const Machine& m, Messages& out, const std::string& prefix, double rod, double bore) {
    if (std::isfinite(rod) && std::isfinite(bore) && rod >= bore) {
        std::string key = prefix;
        key.append(".rod_mm");
        machineError(
            m, out, key,
            substitute(translate("Machine", "\"%1\" must be smaller than the bore (%2 mm), "
                                            "got %3 mm"),
                       {key, formatNumber(bore), formatNumber(rod)}));
    }
}

void checkStroke(const Machine& m, Messages& out, const std::string& prefix, double lmin,
                 double lmax) {
    if (std::isfinite(lmin) && std::isfinite(lmax) && !(lmin < lmax)) {
        std::string key = prefix;
        key.append(".l_max");
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" (%2 m) must be greater than l_min "
                                                     "(%3 m)"),
                                {key, formatNumber(lmax), formatNumber(lmin)}));
    }
}

} // namespace

void checkPinCylinder(const Machine& m, Messages& out, const std::string& prefix,
                      const PinCylinderParams& c) {
    checkRod(m, out, prefix, c.rod_mm, c.bore_mm);
    checkStroke(m, out, prefix, c.l_min, c.l_max);
    if (c.s == 0) {
        std::string key = prefix;
        key.append(".s");
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" must be +1 or −1, got 0"), {key}));
    }
}

void checkConstantArmCylinder(const Machine& m, Messages& out, const std::string& prefix,
                              const ConstantArmCylinderParams& c) {
    checkRod(m, out, prefix, c.rod_mm, c.bore_mm);
    checkStroke(m, out, prefix, c.l_min, c.l_max);
    if (c.rho == 0) {
        std::string key = prefix;
        key.append(".rho");
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" must not be 0 (the cylinder would "
                                                     "need an infinite force)"),
                                {key}));
    }
}

void taskMessage(Messages& out, Severity s, const Task& t, int index, const std::string& field,
                 const std::string& text, const char* code) {
    out.add({s, taskLabel(index, t.name) + ": " + text, index, field, std::nullopt, code});
}

} // namespace lpg::planar
