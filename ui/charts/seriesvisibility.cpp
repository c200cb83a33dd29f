#include "seriesvisibility.h"

#include <algorithm>

namespace lpg::ui {

bool SeriesVisibility::userVisible(const ChartDef& chart, const std::vector<bool>& constant,
                                   std::size_t series) const {
    const SeriesDef& d = chart.series[series];
    // By default a series that never changes (a DOF the plan does not move, a zero demand)
    // starts hidden; its legend entry stays, dimmed, to show it.
    const bool byDefault = d.channel == kNoChannel || !constant[series];
    if (!d.legend)
        return byDefault;
    for (const auto& [key, visible] : choices_)
        if (key == d.key)
            return visible;
    return byDefault;
}

bool SeriesVisibility::visible(const ChartDef& chart, const std::vector<bool>& constant,
                               std::size_t series) const {
    const SeriesDef& d = chart.series[series];
    if (!userVisible(chart, constant, series))
        return false;
    if (d.follows >= 0 && !visible(chart, constant, static_cast<std::size_t>(d.follows)))
        return false;
    if (d.group >= 0 && !userVisible(chart, constant, static_cast<std::size_t>(d.group)))
        return false;
    return true;
}

void SeriesVisibility::toggle(const ChartDef& chart, const std::vector<bool>& constant,
                              std::size_t series) {
    const SeriesDef& d = chart.series[series];
    // The legend shows the user's choice; flip it.
    const bool current = userVisible(chart, constant, series);
    auto it = std::find_if(choices_.begin(), choices_.end(),
                           [&](const auto& e) { return e.first == d.key; });
    if (it != choices_.end())
        it->second = !current;
    else
        choices_.emplace_back(d.key, !current);
}

} // namespace lpg::ui
