// Fuzz target: the Python-literal listing importer (+ validation and computation).

#include "fuzzcommon.h"

#include "plan/listingimport.h"
#include "json/jsonvalue.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lpg;
    static const MachineRef machine = [] {
        Messages m;
        json::Value ref{json::Object{}};
        ref.set("preset", json::Value("material_handler_35t"));
        return resolveMachine(ref, fuzz::presets(), m);
    }();
    Messages m;
    const Plan plan = importListing(std::string_view(reinterpret_cast<const char*>(data), size),
                                    machine, "fuzz", m);
    if (m.hasErrors())
        return 0;
    fuzz::checkPlan(plan);
    return 0;
}
