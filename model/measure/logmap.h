#pragma once

// The mapping of a measured log onto LPG's channels (measurements.md §1, "*.lpg-log-map.json"):
// which column holds the time and which one each channel, with its unit or a scale and offset.
// Qt-free.

#include "core/messages.h"
#include "json/jsonvalue.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::meas {

inline constexpr std::string_view kMapFormat = "lpg-log-map";

enum class TimeUnit { Seconds, Milliseconds, Iso8601 };

//! One mapped channel: LPG channel key ← log column, value·scale + offset in the channel's unit.
struct MappedChannel {
    std::string channel; //!< LPG CSV channel name ("boom_angle_deg")
    std::string column;  //!< log column header ("Winkel Ausleger")
    std::string unit;    //!< the log's unit ("MPa"); empty when scale/offset are given
    double scale = 1, offset = 0;
};

struct LogMap {
    char delimiter = 0; //!< ',', ';', '\t'; 0 = auto
    char decimal = 0;   //!< '.', ','; 0 = auto
    std::string time_column;
    TimeUnit time_unit = TimeUnit::Seconds;
    std::vector<MappedChannel> channels; //!< in the file's order (the first is the default
                                         //!< alignment reference)
};

//! Reads a mapping document; errors name the key ("channels.boom_angle_deg.unit").
LogMap logMapFromJson(const json::Value& doc, Messages& messages);
json::Value logMapToJson(const LogMap& m);

//! A physical unit: its dimension and the factor to SI.
struct Unit {
    std::string_view dimension; //!< "pressure", "angle", …
    double to_si = 1;
};
//! The units LPG converts (bar/MPa/kPa/Pa/psi, deg/rad, m/mm, m/s, deg/s/rad/s, kN/N, kNm/Nm,
//! kW/W, l/min, kg …); nullopt for an unknown one.
std::optional<Unit> findUnit(std::string_view name);

//! Sets `scale`/`offset` of every channel with a unit from the channel's display unit
//! (`channelUnit`, e.g. "bar"); an unknown channel (`channelUnit` returns nullopt) or a unit of
//! another dimension is an error naming the key.
void resolveUnits(LogMap& m,
                  const std::function<std::optional<std::string>(const std::string&)>& channelUnit,
                  Messages& messages);

} // namespace lpg::meas
