#pragma once

// The charts on screen, top to bottom, as the chart panel shows them: one chart backend per
// ChartDef in the panel's stack layout, styled for the palette, laid out on the shared time
// axis (ChartLayout::geometry), with the decimated data of the time window (ChartData) and
// the axes fitted to it (ChartLayout::ranges), and the legend choices (SeriesVisibility)
// applied. The panel decides what to show and when; this keeps the charts in step with it.

#include "actuatorcolours.h"
#include "chartbackend.h"
#include "chartlayout.h"
#include "chartoverlay.h"
#include "seriesvisibility.h"

#include <QFont>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QVBoxLayout;

namespace lpg::ui {

class TimeWindow;

class ChartStack {
public:
    //! Charts in `layout` (of `parent`) reporting to `host`, showing `window` of the profile
    //! set with setProfile(); palette and font are `owner`'s, the colours `colours`.
    ChartStack(ChartHost& host, const QWidget* owner, QWidget* parent, QVBoxLayout* layout,
               const TimeWindow& window, const ActuatorColours& colours);
    ~ChartStack();
    ChartStack(const ChartStack&) = delete;
    ChartStack& operator=(const ChartStack&) = delete;

    //! The profile the charts show; none while the plan has errors (the charts stay, empty).
    void setProfile(const Profile* profile) { profile_ = profile; }
    //! Charts for these definitions (of the profile), replacing the ones shown: styled, laid
    //! out and filled.
    void build(std::vector<ChartDef> charts);
    void clear();
    //! The data changed, the charts did not: the constant-series defaults may have.
    void updateConstants();
    //! Height of a chart without the time axis [px]; below it the stack scrolls.
    static int minimumChartHeight();

    int count() const { return static_cast<int>(charts_.size()); }
    bool empty() const { return charts_.empty(); }
    const ChartDef& def(int chart) const { return at(chart).def; }
    ChartBackend& backend(int chart) const { return *at(chart).backend; }
    //! The chart exists.
    bool has(int chart) const { return chart >= 0 && chart < count(); }
    //! Shown: the user's choice and that of the series it follows.
    bool isVisible(int chart, std::size_t series) const;
    //! Time extent of the points shown [s].
    std::pair<double, double> extent(int chart, std::size_t series) const {
        return at(chart).extent.at(series);
    }
    //! The row of the axis titles above the plot [px].
    double titleHeight(int chart) const { return at(chart).titleHeight; }

    // --- legend choices ---------------------------------------------------------------------
    const SeriesVisibility& visibility() const { return visibility_; }
    void setVisibility(const SeriesVisibility& v) { visibility_ = v; }
    //! Flips a series with a legend entry; its chart is refreshed.
    void toggle(int chart, std::size_t series);

    // --- value axes set by a rubber band ----------------------------------------------------
    using Manual = std::optional<std::pair<double, double>>;
    const Manual& manual(int chart, int axis) const { return at(chart).manual[axis]; }
    void setManual(int chart, int axis, Manual range) { at(chart).manual[axis] = range; }
    void clearManual();

    // --- style and layout -------------------------------------------------------------------
    //! Background, text, grid and pens for the owner's palette (and fonts).
    void applyPalette();
    //! Legend and plot of every chart for its size, and their data.
    void layoutAll();
    //! A chart was resized: laid out again, new data if its plot size changed.
    void resized(int chart);
    //! Legend and plot of every chart for its size, without new data (an image export).
    void layoutOnly();
    QFont labelFont() const;
    QFont titleFont() const;

    // --- data -------------------------------------------------------------------------------
    //! Decimated data of the window for every chart (or `chart`) and the axes fitted to it;
    //! empty series without a profile.
    void refresh(int chart = -1);
    //! Readout of the visible series of a chart at sample k of the profile, in their colours.
    std::vector<ChartOverlay::Line> readout(int chart, std::size_t k) const;
    //! The channels of every visible series, once each, top to bottom.
    std::vector<std::size_t> visibleChannels() const;
    //! Repaints every chart's overlay.
    void update();

private:
    struct Chart {
        ChartDef def;
        std::vector<bool> constant; //!< the series does not change over the whole plan
        std::unique_ptr<ChartBackend> backend;
        std::vector<std::pair<double, double>> extent; //!< time extent of the points shown
        Manual manual[2];                              //!< y ranges set by a rubber band
        bool last = false;                             //!< the bottom chart (time axis title)
        int plotWidth = 0;       //!< the width the series were decimated for [px]
        int plotHeight = 0;      //!< the height the value ticks were chosen for [px]
        double titleHeight = 16; //!< the row of the axis titles and the legend [px]
        bool dense = false;      //!< many samples per pixel: thin pens, no antialiasing
    };

    Chart& at(int chart) const { return *charts_.at(static_cast<std::size_t>(chart)); }
    bool userVisible(const Chart& c, std::size_t i) const;
    bool visible(const Chart& c, std::size_t i) const;
    void applyVisibility(Chart& c);
    void applyPens(Chart& c);
    //! The neutral colour of a total, a fixed series colour, else the actuator's.
    QColor seriesColour(const SeriesDef& d, const QPalette& pal) const;
    void layout(Chart& c);
    void refreshCharts(const std::vector<Chart*>& charts);
    //! Axes (fitted to the data or as zoomed) and pens for the sample density.
    void applyRanges(Chart& c, const ChartLayout::Ranges& r);

    ChartHost& host_;
    const QWidget* owner_;
    QWidget* parent_;
    QVBoxLayout* layout_;
    const TimeWindow& window_;
    const ActuatorColours& colours_;
    const Profile* profile_ = nullptr;
    std::vector<std::unique_ptr<Chart>> charts_;
    SeriesVisibility visibility_;
};

} // namespace lpg::ui
