#pragma once

// What the charts paint over the plot, whatever draws the series: the axis titles above it,
// the windows of the selected tasks (every copy and cycle, at least 1 px wide), the second
// cursor's band and dashed line, the cursor, and while the mouse is over a chart the dotted
// hover line with a readout box of every visible series beside it. Painting only; the panel
// hands in the state (TimeWindow, TaskWindows) and the readout.

#include <QColor>
#include <QCoreApplication>
#include <QFont>
#include <QList>
#include <QPalette>
#include <QRectF>
#include <QString>

#include <utility>
#include <vector>

class QPainter;

namespace lpg {
class TaskWindows;
}

namespace lpg::ui {

class TimeWindow;

class ChartOverlay {
    Q_DECLARE_TR_FUNCTIONS(lpg::ui::ChartPanel)

public:
    //! A line of the readout box; an invalid colour for a line without a swatch (the time).
    struct Line {
        QString text;
        QColor colour;
    };

    //! The axis titles above the plot: the left one at the left, the right one (if its axis
    //! is shown) at the right, across `width`.
    static void paintTitles(QPainter* painter, const QString (&titles)[2], bool rightAxis,
                            double width, double height, const QFont& font, const QColor& text);
    //! Instead of the overlay while there is no profile.
    static void paintPlaceholder(QPainter* painter, const QRectF& plot, const QPalette& palette,
                                 bool computing);
    //! Task windows, cursors and (with a hover time) the hover line and `readout`.
    static void paint(QPainter* painter, const QRectF& plot, const QPalette& palette,
                      const TimeWindow& window, const TaskWindows& tasks,
                      const QList<int>& highlighted, const std::vector<Line>& readout,
                      const QFont& labelFont);

    //! An ensemble's time bands over the power chart (variability.md §3): per window
    //! [start_j, start_j + window) the P5–P95 band of the total demand and its P50 [kW].
    struct Band {
        std::vector<double> start, p5, p50, p95; //!< [s], [kW]
        double window_s = 60;
        QString label; //!< drawn at the plot's top left
    };
    //! Paints `band` as steps on the plot: time from `window`, values on the axis `range`
    //! [kW]; clipped to the plot.
    static void paintBand(QPainter* painter, const QRectF& plot, const TimeWindow& window,
                          std::pair<double, double> range, const Band& band, const QColor& colour,
                          const QFont& font);

    //! The tasks' shading: the highlight colour, a little stronger on a dark palette.
    static QColor shadeColour(const QPalette& palette);
    static bool isDark(const QPalette& palette);
};

} // namespace lpg::ui
