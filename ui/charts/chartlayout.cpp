#include "chartlayout.h"

#include "actuatorcolours.h"
#include "units.h"

#include "profile/profilequery.h"
#include "profile/summary.h"

#include <QFontMetrics>

#include <algorithm>
#include <cmath>
#include <span>

namespace lpg::ui {

namespace {

constexpr double kSeriesWidth = 1.6;              // pen width of an actuator's series [px]
constexpr double kTotalWidth = 2.4;               // pen width of the totals [px]
constexpr std::size_t kDenseSamplesPerPixel = 16; // above: thin aliased pens

QString channelLabel(const std::string& label, const Machine* machine) {
    return machineText("Channel", label, machine);
}

//! The quantity an axis of this chart shows in this display unit.
QString quantityName(ChartKind kind, LoadQuantity load, const QString& unit) {
    using K = ChartKind;
    switch (kind) {
    case K::Position:
        if (unit == QStringLiteral("°"))
            return ChartLayout::tr("Joint angle");
        if (unit == QStringLiteral("m"))
            return ChartLayout::tr("Position");
        return ChartLayout::tr("Speed");
    case K::Velocity:
        if (unit == QStringLiteral("°/s"))
            return ChartLayout::tr("Joint velocity");
        if (unit == QStringLiteral("m/s"))
            return ChartLayout::tr("Velocity");
        return ChartLayout::tr("Rate");
    case K::Acceleration:
        return ChartLayout::tr("Acceleration");
    case K::Load:
        switch (load) {
        case LoadQuantity::Force:
            return ChartLayout::tr("Force");
        case LoadQuantity::Pressure:
            return ChartLayout::tr("Pressure");
        case LoadQuantity::Torque:
            return ChartLayout::tr("Torque");
        }
        break;
    case K::Power:
        return ChartLayout::tr("Power");
    case K::Powertrain:
        if (unit == QStringLiteral("bar"))
            return ChartLayout::tr("Pump pressure");
        if (unit == QStringLiteral("l/min"))
            return ChartLayout::tr("Pump flow");
        if (unit == QStringLiteral("kW"))
            return ChartLayout::tr("Power");
        if (unit == QStringLiteral("l/h"))
            return ChartLayout::tr("Fuel");
        if (unit == QStringLiteral("g/s"))
            return ChartLayout::tr("Hydrogen");
        if (unit == QStringLiteral("%"))
            return ChartLayout::tr("State of charge");
        return ChartLayout::tr("Powertrain");
    }
    return {};
}

//! One chart of these series; the axis units are those of its first series on each axis.
//! `titleSuffix` follows the left axis title (" · ls").
void addChart(std::vector<ChartDef>& charts, ChartKind kind, LoadQuantity load,
              std::vector<SeriesDef> defs, const QString& titleSuffix = {}) {
    ChartDef chart;
    chart.kind = kind;
    chart.series = std::move(defs);
    for (const SeriesDef& d : chart.series)
        if (chart.units[d.axis].isEmpty())
            chart.units[d.axis] = d.unit;
    for (int a = 0; a < 2; ++a)
        if (!chart.units[a].isEmpty())
            chart.titles[a] = ChartLayout::tr("%1 [%2]").arg(
                quantityName(kind, load, chart.units[a]), chart.units[a]);
    if (!chart.titles[0].isEmpty())
        chart.titles[0] += titleSuffix;
    charts.push_back(std::move(chart));
}

//! Split by display unit: the most common on the left axis, the next on the right.
void addByUnit(std::vector<ChartDef>& charts, ChartKind kind, LoadQuantity load,
               std::vector<SeriesDef> defs, const QString& titleSuffix = {}) {
    std::vector<std::pair<QString, int>> units;
    for (const SeriesDef& d : defs) {
        auto it = std::find_if(units.begin(), units.end(),
                               [&](const auto& u) { return u.first == d.unit; });
        if (it == units.end())
            units.emplace_back(d.unit, 1);
        else
            ++it->second;
    }
    std::stable_sort(units.begin(), units.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    for (std::size_t u0 = 0; u0 < units.size(); u0 += 2) {
        std::vector<SeriesDef> chart;
        for (SeriesDef d : defs) {
            if (d.unit == units[u0].first) {
                d.axis = 0;
            } else if (u0 + 1 < units.size() && d.unit == units[u0 + 1].first) {
                d.axis = 1;
                d.name = ChartLayout::tr("%1 (right axis, %2)").arg(d.name, d.unit);
            } else {
                continue;
            }
            chart.push_back(std::move(d));
        }
        addChart(charts, kind, load, std::move(chart), titleSuffix);
    }
}

//! A powertrain channel (powertrain.md §3.1) the charts show: its legend text and colour.
struct PowertrainSeries {
    const char* channel;
    const char* name; //!< translated in the context of ChartLayout
    int colour;       //!< ActuatorColours::seriesColours() entry; −1 = the total's
};

// The pump, the prime mover and the energy carrier, each a chart.
constexpr PowertrainSeries kPumpSeries[] = {
    {"pump_pressure_bar", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "Pump pressure"), 0},
    {"pump_flow_l_min", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "Pump flow"), 1},
};
constexpr PowertrainSeries kPrimeMoverSeries[] = {
    {"prime_mover_kW", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "Prime mover"), -1},
    {"fc_kW", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "Fuel cell"), 2},
    {"battery_kW", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "Battery"), 0},
};
constexpr PowertrainSeries kCarrierSeries[] = {
    {"fuel_l_h", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "Fuel rate"), 6},
    {"h2_g_s", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "Hydrogen"), 5},
    {"battery_soc_pct", QT_TRANSLATE_NOOP("lpg::ui::ChartPanel", "State of charge"), 2},
};

} // namespace

// --- which series in which chart --------------------------------------------------------------

ChannelRole ChartLayout::loadRole(LoadQuantity q) {
    switch (q) {
    case LoadQuantity::Force:
        return ChannelRole::Force;
    case LoadQuantity::Pressure:
        return ChannelRole::Pressure;
    case LoadQuantity::Torque:
        return ChannelRole::Torque;
    }
    return ChannelRole::Force;
}

bool ChartLayout::hasLoad(const ChannelLayout& layout, LoadQuantity q) {
    return std::any_of(layout.specs.begin(), layout.specs.end(),
                       [&](const ChannelSpec& s) { return s.role == loadRole(q); });
}

LoadQuantity ChartLayout::availableLoad(const ChannelLayout& layout, LoadQuantity wanted) {
    if (hasLoad(layout, wanted))
        return wanted;
    for (LoadQuantity q : {LoadQuantity::Force, LoadQuantity::Pressure, LoadQuantity::Torque})
        if (hasLoad(layout, q))
            return q;
    return wanted;
}

std::vector<ChartDef> ChartLayout::charts(const ChannelLayout& layout, const Summary& summary,
                                          const Machine* machine, const ActuatorColours& colours,
                                          LoadQuantity load, bool accelerations,
                                          const std::string& variant) {
    std::vector<ChartDef> charts;

    auto dofLabel = [&](const std::string& dof) {
        const int c = positionChannel(layout, dof);
        return c >= 0 ? channelLabel(layout.specs[static_cast<std::size_t>(c)].label, machine)
                      : toQString(dof);
    };
    auto actuatorLabel = [&](const std::string& id) {
        if (const ActuatorSummary* a = summary.findActuator(id); a && !a->label.empty())
            return channelLabel(a->label, machine);
        return toQString(id);
    };
    auto series = [&](ChartKind kind, std::size_t c) {
        const ChannelSpec& spec = layout.specs[c];
        SeriesDef d;
        d.channel = c;
        d.key = std::to_string(static_cast<int>(kind)) + '/' + spec.name;
        d.unit = unitText(spec.unit);
        d.scale = spec.scale;
        return d;
    };
    auto add = [&](ChartKind kind, std::vector<SeriesDef> defs) {
        addChart(charts, kind, load, std::move(defs));
    };
    auto byUnit = [&](ChartKind kind, std::vector<SeriesDef> defs) {
        addByUnit(charts, kind, load, std::move(defs));
    };

    for (ChartKind kind : {ChartKind::Position, ChartKind::Velocity, ChartKind::Acceleration}) {
        if (kind == ChartKind::Acceleration && !accelerations)
            continue;
        const ChannelRole role = kind == ChartKind::Position   ? ChannelRole::Position
                                 : kind == ChartKind::Velocity ? ChannelRole::Velocity
                                                               : ChannelRole::Acceleration;
        std::vector<SeriesDef> defs;
        for (std::size_t c = 0; c < layout.specs.size(); ++c) {
            const ChannelSpec& spec = layout.specs[c];
            if (spec.role != role)
                continue;
            SeriesDef d = series(kind, c);
            d.name = dofLabel(spec.dof);
            d.colourKey = colours.actuatorOfDof(spec.dof);
            defs.push_back(std::move(d));
        }
        if (!defs.empty())
            byUnit(kind, std::move(defs));
    }

    {
        const ChannelRole role = loadRole(load);
        std::vector<SeriesDef> defs;
        for (std::size_t c = 0; c < layout.specs.size(); ++c) {
            const ChannelSpec& spec = layout.specs[c];
            if (spec.role != role)
                continue;
            SeriesDef d = series(ChartKind::Load, c);
            d.name = channelLabel(spec.label, machine);
            d.colourKey = spec.actuator;
            defs.push_back(std::move(d));
        }
        if (!defs.empty())
            byUnit(ChartKind::Load, std::move(defs));
    }

    if (!layout.demands.empty()) {
        std::vector<SeriesDef> defs;
        const QString firstUnit = unitText(layout.specs[layout.demands.front()].unit);
        auto append = [&](SeriesDef d) {
            d.axis = d.unit == firstUnit || d.channel == kNoChannel ? 0 : 1;
            defs.push_back(std::move(d));
            return static_cast<int>(defs.size()) - 1;
        };
        std::vector<std::pair<std::string, int>> demandOf;
        for (std::size_t c : layout.demands) {
            SeriesDef d = series(ChartKind::Power, c);
            d.name = actuatorLabel(layout.specs[c].actuator);
            d.colourKey = layout.specs[c].actuator;
            demandOf.emplace_back(layout.specs[c].actuator, append(std::move(d)));
        }
        int total = -1;
        if (layout.hasTotals()) {
            SeriesDef d = series(ChartKind::Power, layout.total_demand);
            d.name = tr("Total");
            d.total = true;
            total = append(std::move(d));
        }
        if (!layout.recoverables.empty()) {
            SeriesDef toggle;
            toggle.key = std::to_string(static_cast<int>(ChartKind::Power)) + "/recoverable";
            toggle.name = tr("Recoverable");
            toggle.unit = firstUnit;
            toggle.total = true;
            toggle.dashed = true;
            const int group = append(std::move(toggle));
            for (std::size_t c : layout.recoverables) {
                SeriesDef d = series(ChartKind::Power, c);
                d.name = tr("%1 recoverable").arg(actuatorLabel(layout.specs[c].actuator));
                d.colourKey = layout.specs[c].actuator;
                d.dashed = true;
                d.legend = false;
                d.group = group;
                for (const auto& [id, index] : demandOf)
                    if (id == layout.specs[c].actuator)
                        d.follows = index;
                append(std::move(d));
            }
            if (layout.hasTotals()) {
                SeriesDef d = series(ChartKind::Power, layout.total_recoverable);
                d.name = tr("Total recoverable");
                d.total = true;
                d.dashed = true;
                d.legend = false;
                d.group = group;
                d.follows = total;
                append(std::move(d));
            }
        }
        add(ChartKind::Power, std::move(defs));
    }
    for (ChartDef& c : powertrainCharts(layout, variant))
        charts.push_back(std::move(c));
    return charts;
}

std::vector<ChartDef> ChartLayout::powertrainCharts(const ChannelLayout& layout,
                                                    const std::string& variant) {
    std::vector<ChartDef> charts;
    const QString suffix = variant.empty() || variant == "default"
                               ? QString()
                               : tr(" · variant %1").arg(toQString(variant));
    auto group = [&](std::span<const PowertrainSeries> wanted) {
        std::vector<SeriesDef> defs;
        for (const PowertrainSeries& w : wanted) {
            const int c = layout.find(w.channel);
            if (c < 0)
                continue;
            const ChannelSpec& spec = layout.specs[static_cast<std::size_t>(c)];
            SeriesDef d;
            d.channel = static_cast<std::size_t>(c);
            d.key = std::to_string(static_cast<int>(ChartKind::Powertrain)) + '/' + spec.name;
            d.name = tr(w.name);
            d.unit = unitText(spec.unit);
            d.scale = spec.scale;
            d.colour = w.colour;
            d.total = w.colour < 0;
            defs.push_back(std::move(d));
        }
        if (!defs.empty())
            addByUnit(charts, ChartKind::Powertrain, LoadQuantity::Force, std::move(defs), suffix);
    };
    group(kPumpSeries);
    group(kPrimeMoverSeries);
    group(kCarrierSeries);
    return charts;
}

std::string ChartLayout::signature(const ChannelLayout* layout, const Summary* summary,
                                   LoadQuantity load, bool accelerations,
                                   const std::string& variant) {
    std::string signature = std::to_string(static_cast<int>(load)) + (accelerations ? "a" : "-");
    if (layout)
        for (const ChannelSpec& s : layout->specs) {
            signature += '|';
            signature += s.name;
        }
    if (summary)
        for (const ActuatorSummary& a : summary->actuators) {
            signature += '|';
            signature += a.label;
        }
    if (!variant.empty()) {
        signature += "|variant ";
        signature += variant;
    }
    return signature;
}

bool ChartLayout::isConstant(const Profile& p, std::size_t channel) {
    const Eigen::ArrayXd& col = p.columns[channel];
    const double first = col.size() > 0 ? col[0] : 0;
    for (Eigen::Index k = 1; k < col.size(); ++k) // stops at the first change
        if (col[k] != first)
            return false;
    return true;
}

std::vector<bool> ChartLayout::constantSeries(const ChartDef& chart, const Profile& p) {
    std::vector<bool> constant;
    constant.reserve(chart.series.size());
    for (const SeriesDef& d : chart.series)
        constant.push_back(d.channel != kNoChannel && isConstant(p, d.channel));
    return constant;
}

// --- ranges and ticks -------------------------------------------------------------------------

double ChartLayout::niceStep(double span, double ticks) {
    const double raw = span / std::max(1.0, ticks);
    if (!(raw > 0) || !std::isfinite(raw))
        return 1;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw * (1 - 1e-9))
            return m * mag;
    return 10 * mag;
}

QString ChartLayout::tickFormat(double step) {
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
    return QStringLiteral("%.%1f").arg(decimals);
}

std::pair<double, double> ChartLayout::fitValues(double lo, double hi) {
    double y0 = 0, y1 = 1;
    if (lo <= hi) {
        const double pad = std::max(0.04 * (hi - lo), 1e-9 * std::max(1.0, std::abs(hi)));
        y0 = lo - pad;
        y1 = hi + pad;
        if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) { // flat
            y0 = lo - std::max(1.0, std::abs(lo) * 0.1);
            y1 = hi + std::max(1.0, std::abs(hi) * 0.1);
        }
    }
    return {y0, y1};
}

std::pair<double, double> ChartLayout::bandValues(double lo, double hi, const QRectF& plot,
                                                  double top, double bottom) {
    auto valueAt = [&](double y) { return hi - (y - plot.top()) / plot.height() * (hi - lo); };
    return {valueAt(bottom), valueAt(top)};
}

ChartLayout::Ranges ChartLayout::ranges(double t0, double t1, const QSizeF& plot,
                                        double labelHeight, const DataRange& data,
                                        const std::optional<std::pair<double, double>> (&manual)[2],
                                        std::size_t samples) {
    Ranges r;
    r.x = {t0, t1};
    r.xStep = niceStep(std::max(t1 - t0, 1e-9), std::max(2.0, plot.width() / 90));
    // Decimated from many samples per pixel the lines are vertical strokes in every column:
    // antialiased, wide pens cost many times the time and show nothing more.
    r.dense =
        samples > kDenseSamplesPerPixel * static_cast<std::size_t>(std::max(50.0, plot.width()));
    for (int a = 0; a < 2; ++a) {
        const auto [y0, y1] = manual[a] ? *manual[a] : fitValues(data.lo[a], data.hi[a]);
        const double minSpacing = 1.7 * labelHeight;
        r.y[a] = {y0, y1};
        r.yStep[a] = niceStep(y1 - y0, std::max(1.0, plot.height() / minSpacing));
    }
    return r;
}

// --- drawing ----------------------------------------------------------------------------------

QPen ChartLayout::pen(const SeriesDef& s, bool dense, const QColor& colour) {
    QPen pen(colour);
    // Dense: the raster engine's fast path (1 px, aliased) instead of stroking each of the
    // thousands of vertical min/max strokes.
    pen.setWidthF(dense ? (s.total ? 2.0 : 1.0) : (s.total ? kTotalWidth : kSeriesWidth));
    pen.setCapStyle(Qt::FlatCap);
    if (s.dashed && dense) {
        // Dashes along thousands of vertical strokes cost 40 ms a paint and read as a smear:
        // a light solid band instead (the legend marker shows which style).
        QColor light = pen.color();
        light.setAlphaF(0.45f);
        pen.setColor(light);
    } else if (s.dashed) {
        pen.setDashPattern({4, 3});
    }
    return pen;
}

ChartLayout::Geometry ChartLayout::geometry(const ChartDef& chart, QSizeF size, bool anyRight,
                                            bool last, const QFont& labelFont,
                                            const QFont& titleFont) {
    const QFontMetrics fm(labelFont);
    const QFontMetrics tfm(titleFont);
    const double side = fm.horizontalAdvance(QStringLiteral("−8888.8")) + 10;
    const double left = side;
    const double right = anyRight ? side : fm.horizontalAdvance(QStringLiteral("8888")) / 2.0 + 8;
    const double width = std::max(40.0, size.width() - left - right);
    const double title0 = tfm.horizontalAdvance(chart.titles[0]) + 14;
    const double title1 =
        chart.titles[1].isEmpty() ? 0 : tfm.horizontalAdvance(chart.titles[1]) + 14;
    const double legendLeft = std::max(left, 6 + title0);
    const double legendWidth = std::max(40.0, size.width() - 6 - title1 - legendLeft);

    // The legend on top, in as many rows as its entries need.
    double rowWidth = 0;
    int rows = 1;
    for (const SeriesDef& s : chart.series) {
        if (!s.legend)
            continue;
        const double w = fm.horizontalAdvance(s.name) + fm.height() * 2.2 + 10;
        if (rowWidth > 0 && rowWidth + w > legendWidth) {
            ++rows;
            rowWidth = 0;
        }
        rowWidth += w;
    }
    const double legendHeight = rows * (fm.height() + 4) + 2;
    const double bottom = last ? 2 * fm.height() + 12 : 6;
    const double top = legendHeight + 3;
    Geometry g;
    g.titleHeight = fm.height() + 4;
    g.legend = QRectF(legendLeft, 0, legendWidth, legendHeight);
    g.plot = QRectF(left, top, width, std::max(20.0, size.height() - top - bottom));
    return g;
}

int ChartLayout::timeAxisHeight(const QFont& labelFont) {
    return 2 * QFontMetrics(labelFont).height() + 6;
}

} // namespace lpg::ui
