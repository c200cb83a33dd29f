#include "chartstack.h"

#include "chartdata.h"
#include "timewindow.h"
#include "units.h"

#include "profile/decimate.h"
#include "profile/profilequery.h"

#include <QFontMetricsF>
#include <QVBoxLayout>
#include <QWidget>

#include <algorithm>

namespace lpg::ui {

namespace {
constexpr int kMinChartHeight = 86; // pixels; below that the stack scrolls
} // namespace

ChartStack::ChartStack(ChartHost& host, const QWidget* owner, QWidget* parent, QVBoxLayout* layout,
                       const TimeWindow& window, const ActuatorColours& colours)
    : host_(host)
    , owner_(owner)
    , parent_(parent)
    , layout_(layout)
    , window_(window)
    , colours_(colours) {}

ChartStack::~ChartStack() {
    clear();
}

int ChartStack::minimumChartHeight() {
    return kMinChartHeight;
}

void ChartStack::clear() {
    // Out of reach of the charts' callbacks first; the backends delete their widgets.
    auto old = std::move(charts_);
    charts_.clear();
}

void ChartStack::build(std::vector<ChartDef> defs) {
    clear();
    for (std::size_t i = 0; i < defs.size(); ++i) {
        auto chart = std::make_unique<Chart>();
        Chart& c = *chart;
        c.def = std::move(defs[i]);
        c.constant = ChartLayout::constantSeries(c.def, *profile_);
        c.extent.assign(c.def.series.size(), {0, 0});
        c.backend = createChartBackend(host_, static_cast<int>(i), c.def, kMinChartHeight, parent_);
        layout_->addWidget(c.backend->widget(), 1);
        charts_.push_back(std::move(chart));
    }
    if (!charts_.empty()) {
        // The bottom chart also holds the time axis labels and title: taller by that much,
        // so the plots are the same height (the layout shares out the rest equally).
        Chart& last = *charts_.back();
        last.last = true;
        last.backend->setMinimumHeight(kMinChartHeight + ChartLayout::timeAxisHeight(labelFont()));
    }
    applyPalette();
    for (auto& c : charts_)
        applyVisibility(*c);
    layoutAll();
}

void ChartStack::updateConstants() {
    for (auto& c : charts_) {
        c->constant = ChartLayout::constantSeries(c->def, *profile_);
        applyVisibility(*c);
    }
}

bool ChartStack::userVisible(const Chart& c, std::size_t i) const {
    return visibility_.userVisible(c.def, c.constant, i);
}

bool ChartStack::visible(const Chart& c, std::size_t i) const {
    return visibility_.visible(c.def, c.constant, i);
}

bool ChartStack::isVisible(int chart, std::size_t series) const {
    const Chart& c = at(chart);
    return visible(c, series) && c.backend->isSeriesShown(series);
}

void ChartStack::toggle(int chart, std::size_t series) {
    Chart& c = at(chart);
    visibility_.toggle(c.def, c.constant, series);
    applyVisibility(c);
    refreshCharts({&c});
}

void ChartStack::clearManual() {
    for (auto& c : charts_)
        c->manual[0] = c->manual[1] = std::nullopt;
}

// --- style and layout -------------------------------------------------------------------------

QFont ChartStack::labelFont() const {
    QFont f = owner_->font();
    f.setPointSizeF(std::max(7.0, f.pointSizeF() - 1));
    return f;
}

QFont ChartStack::titleFont() const {
    QFont f = labelFont();
    f.setBold(true);
    return f;
}

void ChartStack::applyVisibility(Chart& c) {
    const QColor text = owner_->palette().color(QPalette::WindowText);
    QColor dim = text;
    dim.setAlphaF(0.35f);
    for (std::size_t i = 0; i < c.def.series.size(); ++i) {
        const SeriesDef& d = c.def.series[i];
        // The legend shows the user's choice (a recoverable entry stays lit while its
        // demand is off), dimmed when off.
        c.backend->setSeriesVisible(i, visible(c, i) || d.channel == kNoChannel, d.legend,
                                    userVisible(c, i), text, dim);
    }
}

void ChartStack::applyPalette() {
    const QPalette pal = owner_->palette();
    ChartStyle style;
    style.base = pal.color(QPalette::Base);
    style.text = pal.color(QPalette::WindowText);
    style.grid = style.text;
    style.grid.setAlphaF(ChartOverlay::isDark(pal) ? 0.18f : 0.14f);
    style.axisLine = style.text;
    style.axisLine.setAlphaF(0.45f);
    style.labelFont = labelFont();
    for (auto& c : charts_) {
        c->backend->setStyle(style);
        applyPens(*c);
    }
}

QColor ChartStack::seriesColour(const SeriesDef& d, const QPalette& pal) const {
    if (d.total)
        return ActuatorColours::totalColour(pal);
    if (d.colour >= 0) {
        const auto& colours = ActuatorColours::seriesColours();
        return colours[static_cast<std::size_t>(d.colour) % colours.size()];
    }
    return colours_.colour(d.colourKey, pal);
}

void ChartStack::applyPens(Chart& c) {
    const QPalette pal = owner_->palette();
    for (std::size_t i = 0; i < c.def.series.size(); ++i) {
        const SeriesDef& d = c.def.series[i];
        c.backend->setSeriesPen(i, ChartLayout::pen(d, c.dense, seriesColour(d, pal)));
    }
    applyVisibility(c);
}

void ChartStack::layout(Chart& c) {
    const bool anyRight = std::any_of(charts_.begin(), charts_.end(),
                                      [](const auto& o) { return o->backend->hasValueAxis(1); });
    const ChartLayout::Geometry g = ChartLayout::geometry(
        c.def, c.backend->viewportSize(), anyRight, c.last, labelFont(), titleFont());
    c.titleHeight = g.titleHeight;
    c.backend->setGeometry(g, c.last, c.last ? ChartLayout::tr("Time [s]") : QString());
}

void ChartStack::layoutAll() {
    for (auto& c : charts_) {
        layout(*c);
        refreshCharts({c.get()});
    }
}

void ChartStack::layoutOnly() {
    for (auto& c : charts_)
        layout(*c);
}

void ChartStack::resized(int chart) {
    if (!has(chart))
        return;
    Chart& c = at(chart);
    layout(c);
    // The width sets the decimation, the height the value ticks.
    const QRectF plot = c.backend->plotArea();
    if (static_cast<int>(plot.width()) != c.plotWidth ||
        static_cast<int>(plot.height()) != c.plotHeight)
        refreshCharts({&c});
}

void ChartStack::update() {
    for (auto& c : charts_)
        c->backend->update();
}

// --- data -------------------------------------------------------------------------------------

void ChartStack::refresh(int chart) {
    std::vector<Chart*> charts;
    for (int i = 0; i < count(); ++i)
        if (chart < 0 || i == chart)
            charts.push_back(&at(i));
    refreshCharts(charts);
}

void ChartStack::refreshCharts(const std::vector<Chart*>& charts) {
    // Every visible series decimated for the window and its plot width (ChartData, in
    // parallel); series and axes are set afterwards, axes first while the series are empty —
    // Qt Charts recomputes a series' geometry on every axis change, and that costs as much as
    // the new data.
    struct Shown {
        Chart* chart;
        std::size_t series;
    };
    std::vector<Shown> shown;
    std::vector<ChartData::Request> requests;
    SampleRange range;
    if (profile_)
        range = sampleRange(window_.start(), window_.end(), profile_->dt, profile_->size);
    for (Chart* c : charts) {
        const QRectF plot = c->backend->plotArea();
        c->plotWidth = static_cast<int>(plot.width());
        c->plotHeight = static_cast<int>(plot.height());
        for (std::size_t i = 0; i < c->def.series.size(); ++i) {
            c->extent[i] = {0, 0};
            const SeriesDef& d = c->def.series[i];
            if (profile_ && d.channel != kNoChannel && visible(*c, i)) {
                shown.push_back({c, i});
                requests.push_back({d.channel, d.scale, ChartData::columnsFor(c->plotWidth)});
            }
        }
    }
    const std::vector<ChartData::Points> points =
        profile_ ? ChartData::decimate(*profile_, range, requests)
                 : std::vector<ChartData::Points>();
    const double labelHeight = QFontMetricsF(labelFont()).height();
    for (Chart* c : charts) {
        ChartLayout::DataRange data;
        for (std::size_t j = 0; j < shown.size(); ++j)
            if (shown[j].chart == c) {
                const int axis = c->def.series[shown[j].series].axis;
                data.lo[axis] = std::min(data.lo[axis], points[j].lo);
                data.hi[axis] = std::max(data.hi[axis], points[j].hi);
            }
        const ChartLayout::Ranges r =
            ChartLayout::ranges(window_.start(), window_.end(), c->backend->plotArea().size(),
                                labelHeight, data, c->manual, range.size());
        ChartBackend& b = *c->backend;
        const bool axesChange = r.x != b.timeAxis() ||
                                (b.hasValueAxis(0) && r.y[0] != b.valueAxis(0)) ||
                                (b.hasValueAxis(1) && r.y[1] != b.valueAxis(1));
        for (std::size_t i = 0; i < c->def.series.size(); ++i) {
            const bool isShown = std::any_of(shown.begin(), shown.end(), [&](const Shown& j) {
                return j.chart == c && j.series == i;
            });
            if ((axesChange || !isShown) && b.pointCount(i) > 0)
                b.clearPoints(i);
        }
        applyRanges(*c, r);
    }
    for (std::size_t j = 0; j < shown.size(); ++j) {
        Chart& c = *shown[j].chart;
        c.backend->setPoints(shown[j].series, points[j].points);
        if (!points[j].points.isEmpty())
            c.extent[shown[j].series] = {points[j].points.front().x(), points[j].points.back().x()};
    }
}

void ChartStack::applyRanges(Chart& c, const ChartLayout::Ranges& r) {
    if (r.dense != c.dense) {
        c.dense = r.dense;
        applyPens(c);
    }
    ChartBackend& b = *c.backend;
    b.setAntialiasing(!r.dense);
    b.setTimeAxis(r.x, r.xStep, ChartLayout::tickFormat(r.xStep));
    for (int a = 0; a < 2; ++a) {
        if (!b.hasValueAxis(a))
            continue;
        const bool anyVisible = [&] {
            for (std::size_t i = 0; i < c.def.series.size(); ++i)
                if (c.def.series[i].axis == a && c.def.series[i].channel != kNoChannel &&
                    visible(c, i))
                    return true;
            return a == 0;
        }();
        b.setValueAxis(a, r.y[a], r.yStep[a], ChartLayout::tickFormat(r.yStep[a]), anyVisible);
    }
}

std::vector<ChartOverlay::Line> ChartStack::readout(int chart, std::size_t k) const {
    std::vector<ChartOverlay::Line> lines;
    const Chart& c = at(chart);
    const QPalette pal = owner_->palette();
    for (std::size_t i = 0; i < c.def.series.size(); ++i) {
        const SeriesDef& d = c.def.series[i];
        if (d.channel == kNoChannel || !visible(c, i))
            continue;
        const double v = channelValue(*profile_, d.channel, k) * d.scale;
        lines.push_back({ChartOverlay::tr("%1: %2").arg(d.name, formatQuantity(v, d.unit, 4)),
                         seriesColour(d, pal)});
    }
    return lines;
}

std::vector<std::size_t> ChartStack::visibleChannels() const {
    std::vector<std::size_t> channels;
    for (const auto& c : charts_)
        for (std::size_t i = 0; i < c->def.series.size(); ++i) {
            const std::size_t ch = c->def.series[i].channel;
            if (ch != kNoChannel && visible(*c, i) &&
                std::find(channels.begin(), channels.end(), ch) == channels.end())
                channels.push_back(ch);
        }
    return channels;
}

} // namespace lpg::ui
