#pragma once

// Which series of a chart are shown: the user's legend choices, by SeriesDef::key, over the
// defaults (a series that never changes starts hidden), and the rules that tie a series to
// another (a recoverable power follows its demand and the "Recoverable" entry). Pure; the
// choices outlive the charts (a recomputation, a change of the load quantity).

#include "chartlayout.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace lpg::ui {

class SeriesVisibility {
public:
    //! Shown as far as the user's legend choice goes; by default a series that never changes
    //! (`constant`) starts hidden, its legend entry dimmed.
    bool userVisible(const ChartDef& chart, const std::vector<bool>& constant,
                     std::size_t series) const;
    //! Shown: the user's choice, and that of the series it follows and of its group entry.
    bool visible(const ChartDef& chart, const std::vector<bool>& constant,
                 std::size_t series) const;
    //! Flips the user's choice of a series with a legend entry.
    void toggle(const ChartDef& chart, const std::vector<bool>& constant, std::size_t series);

private:
    std::vector<std::pair<std::string, bool>> choices_;
};

} // namespace lpg::ui
