#include "machines/parts/bucket.h"

#include "machines/parts/channels.h"

namespace lpg::parts {

ParamSpec bucketLengthSpec() {
    return spec::length("L_bucket", "Geometry", "Bucket length", "L_k",
                        "Bucket hinge E to the cutting edge T.");
}

ParamSpec bucketMassSpec() {
    return spec::mass("m_bucket", "Masses", "Bucket mass", "m_k",
                      "Empty bucket; with the payload a point mass at (E + T)/2.");
}

ParamSpec bucketWidthSpec() {
    return spec::length("bucket.width", "Bucket", "Bucket width", "b",
                        "Cutting width of the bucket (cutting, penetration and breakout).");
}

ParamSpec operatingMassSpec(std::string_view symbol) {
    return spec::mass("operating_mass", "Masses", "Operating mass", symbol,
                      "Mass of the whole machine; the reference for scaling and the mass the "
                      "drive moves (plus the payload).");
}

ParamSpec enginePowerSpec() {
    return spec::number("engine_power_kW", "Drive", "Rated engine power", "P_eng", "kW", 0, 1e5,
                        true, ScaleLaw::Mass,
                        "For comparison with the peak total demand (not used by the mechanics).");
}

void appendCuttingEdgeChannels(std::vector<ChannelSpec>& out, const char* forceLabel,
                               const char* powerLabel) {
    out.push_back(channel("cutting_force_kN", forceLabel, "kN", 1e-3));
    out.push_back(channel("cutting_power_kW", powerLabel, "kW", 1e-3));
    out.push_back(channel("tip_x_m", "Cutting edge x", "m", 1));
    out.push_back(channel("tip_y_m", "Cutting edge y", "m", 1));
}

} // namespace lpg::parts
