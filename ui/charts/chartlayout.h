#pragma once

// The chart layout, pure: which series go in which chart (from the profile's channel specs),
// how each is drawn (colour key, axis, pen, which legend entry it follows), which are shown,
// the axis ranges and ticks for a time window and the data in it, and where legend and plot
// go in a chart of a given size. No widgets and no Qt Charts: the backend draws what this
// decides (chartbackend.h). The legend choices are SeriesVisibility's.

#include "profile/profile.h"

#include <QCoreApplication>
#include <QPen>
#include <QRectF>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class QFont;

namespace lpg {
class Machine;
struct Summary;
} // namespace lpg

namespace lpg::ui {

class ActuatorColours;

//! What the load chart shows.
enum class LoadQuantity { Force, Pressure, Torque };
//! The kinds of chart, top to bottom; the powertrain charts (pump, prime mover, energy
//! carrier) come last, when the profile has a powertrain variant's channels.
enum class ChartKind { Position, Velocity, Acceleration, Load, Power, Powertrain };

//! SeriesDef::channel of a legend entry that only toggles other series.
inline constexpr std::size_t kNoChannel = SIZE_MAX;

//! One series of a chart, as derived from the channel layout.
struct SeriesDef {
    std::size_t channel = kNoChannel; //!< profile column; kNoChannel for a legend-only toggle
    std::string key;                  //!< visibility key "<chart kind>/<channel name>"
    QString name;                     //!< legend text
    QString unit;                     //!< display unit ("°", "kN")
    double scale = 1;                 //!< display value = SI value × scale
    std::string colourKey;            //!< actuator id; "" with `total` for the neutral colour
    int colour = -1;     //!< ≥ 0: this entry of ActuatorColours::seriesColours() (powertrain)
    bool total = false;  //!< a plan total: neutral colour, thicker
    bool dashed = false; //!< recoverable power
    int axis = 0;        //!< 0 = left axis, 1 = right axis
    int follows = -1;    //!< shown only while that series is (a recoverable with its demand)
    int group = -1;      //!< shown only while that legend entry is on (the dashed series)
    bool legend = true;  //!< has a legend entry
};

//! One chart: its series and the unit and title of each value axis ("" = no such axis).
struct ChartDef {
    ChartKind kind = ChartKind::Position;
    std::vector<SeriesDef> series;
    QString units[2];
    QString titles[2]; //!< "Joint angle [°]", drawn above the axes
};

class ChartLayout {
    Q_DECLARE_TR_FUNCTIONS(lpg::ui::ChartPanel)

public:
    static ChannelRole loadRole(LoadQuantity q);
    //! The layout has channels of this load quantity.
    static bool hasLoad(const ChannelLayout& layout, LoadQuantity q);
    //! `wanted` if the layout has it, else the first of force, pressure, torque it has.
    static LoadQuantity availableLoad(const ChannelLayout& layout, LoadQuantity wanted);

    //! The charts for a layout, top to bottom: positions, velocities, accelerations (if
    //! wanted), the load quantity, power. A chart holds one role; its series are split by
    //! display unit — the unit with the most series on the left axis, the next on the right
    //! (their legend entries say so), further units in a chart of their own. Labels are the
    //! machine's channel labels, translated.
    //!
    //! Then the powertrain group, from the §3.1 channels of powertrain.md the layout has (those
    //! of the plan's first variant, `variant`: its id, "" or "default" for a plan of one):
    //! the pump (pressure [bar] left, flow [l/min] right), the prime mover (prime_mover_kW, and
    //! fc_kW and battery_kW where present) and the energy carrier (fuel [l/h], hydrogen [g/s],
    //! state of charge [%]; split by unit as above). A chart whose channels are all missing is
    //! left out; the axis titles name the variant.
    static std::vector<ChartDef> charts(const ChannelLayout& layout, const Summary& summary,
                                        const Machine* machine, const ActuatorColours& colours,
                                        LoadQuantity load, bool accelerations,
                                        const std::string& variant = {});
    //! The powertrain charts alone (the tail of charts()).
    static std::vector<ChartDef> powertrainCharts(const ChannelLayout& layout,
                                                  const std::string& variant = {});
    //! What the charts are built from: while it stays the same, only the data changes.
    static std::string signature(const ChannelLayout* layout, const Summary* summary,
                                 LoadQuantity load, bool accelerations,
                                 const std::string& variant = {});

    //! The channel never changes over the plan (a DOF the plan does not move, a zero demand).
    static bool isConstant(const Profile& p, std::size_t channel);
    //! isConstant() of every series of a chart (false for a toggle entry).
    static std::vector<bool> constantSeries(const ChartDef& chart, const Profile& p);

    // --- ranges and ticks ---------------------------------------------------------------
    //! A step of 1, 2 or 5 × 10ⁿ that divides `span` into at most about `ticks` intervals.
    static double niceStep(double span, double ticks);
    //! printf format of tick labels at this step ("%.0f", "%.2f").
    static QString tickFormat(double step);
    //! The value axis for data lo … hi: 4 % room above and below (a value at 0 stays off the
    //! axis), ±max(1, 10 %) around a flat line, 0 … 1 without data (lo > hi).
    static std::pair<double, double> fitValues(double lo, double hi);
    //! Values under a rubber band from y = top to bottom on a plot whose axis shows lo … hi.
    static std::pair<double, double> bandValues(double lo, double hi, const QRectF& plot,
                                                double top, double bottom);

    //! The axes of a chart.
    struct Ranges {
        std::pair<double, double> x;
        std::pair<double, double> y[2];
        double xStep = 1;
        double yStep[2] = {1, 1};
        bool dense = false; //!< many samples per pixel
    };
    //! The data range of each value axis, gathered from the series shown.
    struct DataRange {
        double lo[2] = {std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity()};
        double hi[2] = {-std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
    };
    //! The axes for the time window [t0, t1] on a plot of this size: time ticks about 90 px
    //! apart, value ticks at least 1.7 label heights apart (Qt Charts mislabels dynamic ticks
    //! whose labels would overlap), the value axes fitted to `data` unless set by hand; dense
    //! above 16 samples per pixel column.
    static Ranges ranges(double t0, double t1, const QSizeF& plot, double labelHeight,
                         const DataRange& data,
                         const std::optional<std::pair<double, double>> (&manual)[2],
                         std::size_t samples);

    // --- drawing ------------------------------------------------------------------------
    //! The pen of a series: the actuator's colour (the neutral one for a total) at 1.6 px
    //! (totals 2.4 px), dashed if recoverable; when dense 1 px (totals 2 px) and a dashed
    //! series as a light solid band.
    static QPen pen(const SeriesDef& s, bool dense, const QColor& colour);

    //! Where legend and plot go in a chart of `size` (chart coordinates).
    struct Geometry {
        QRectF legend;
        QRectF plot;
        double titleHeight = 16; //!< the row of the axis titles [px]
    };
    //! The tick labels take the same room in every chart so the plots line up on the shared
    //! time axis (`anyRight`: some chart has a right axis); the axis titles sit above the
    //! plot beside the legend, which wraps into as many rows as it needs; only the bottom
    //! chart (`last`) has room for the time axis labels and title.
    static Geometry geometry(const ChartDef& chart, QSizeF size, bool anyRight, bool last,
                             const QFont& labelFont, const QFont& titleFont);
    //! Extra height of the bottom chart for the time axis labels and title [px].
    static int timeAxisHeight(const QFont& labelFont);
};

} // namespace lpg::ui
