#pragma once

// The chart panel: stacked charts of the latest computation on one shared time axis — joint
// positions, joint velocities (accelerations on demand), actuator forces / pressures / torques
// and the power demand with its total and the recoverable power (dashed).
//
// Qt Charts is used only in ui/charts/ (Qt Graphs will replace it; this is the one seam): the
// rest of the application sees times, series names and images. The charts draw a min/max
// decimated view (lpg::decimateMinMax) of the full-resolution profile, recomputed for the
// visible window and the plot width on every computation, zoom and resize; readouts, energies
// and the CSV of the visible range read the full-resolution columns. Nothing here computes
// physics: values are the profile's, scaled by ChannelSpec::scale for display.
//
// Mouse: drag = rubber-band zoom (time only in horizontal-zoom mode), wheel = zoom time about
// the mouse, middle or Ctrl+drag = pan, double-click = reset zoom, click = move the cursor
// (and select the tasks active then), Shift+click = second cursor (Δt and energies), right
// click = menu. Every chart shares the time window; legend entries toggle their series.

#include "actuatorcolours.h"

#include <QList>
#include <QWidget>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class QAction;
class QActionGroup;
class QComboBox;
class QLabel;
class QMenu;
class QPainter;
class QScrollArea;
class QToolBar;
class QVBoxLayout;

namespace lpg {
struct Computation;
}

namespace lpg::ui {

class ChartView;
class PlanDocument;

class ChartPanel : public QWidget {
    Q_OBJECT

public:
    //! What the load chart shows.
    enum class LoadQuantity { Force, Pressure, Torque };
    //! The kinds of chart, top to bottom.
    enum class ChartKind { Position, Velocity, Acceleration, Load, Power };

    explicit ChartPanel(PlanDocument* document, QWidget* parent = nullptr);
    ~ChartPanel() override;

    // --- time window (shared by every chart) ------------------------------------------------
    double viewStart() const { return view0_; } //!< [s]
    double viewEnd() const { return view1_; }   //!< [s]
    //! End of the computed plan [s] (0 without a profile).
    double planEnd() const;
    //! Shows [t0, t1] in every chart (clamped to the plan); the y axes fit the window.
    void setTimeRange(double t0, double t1);
    void resetZoom();
    bool isZoomed() const { return zoomed_; }
    //! Rubber band and wheel change only the time axis (the y axes keep fitting the data).
    void setHorizontalZoomOnly(bool on);
    bool horizontalZoomOnly() const;
    //! Zooms the time axis by `factor` (< 1 = in) about time `t` [s].
    void zoomTime(double t, double factor);

    // --- what is shown ----------------------------------------------------------------------
    void setLoadQuantity(LoadQuantity q);
    LoadQuantity loadQuantity() const { return load_; }
    void setAccelerationsVisible(bool on);
    bool accelerationsVisible() const { return showAccel_; }

    // --- cursors ----------------------------------------------------------------------------
    //! The cursor [s]: the pose view shows this time; clicks and the plan check move it.
    double cursorTime() const { return cursor_; }
    void setCursorTime(double t);
    //! Moves the cursor and, if it is outside the window, pans the window to show it.
    void showTime(double t);
    //! The second cursor [s] for Δt and the energies between the two; none by default.
    std::optional<double> secondCursorTime() const { return second_; }
    void setSecondCursorTime(std::optional<double> t);
    //! The time under the mouse, while it is over a chart.
    std::optional<double> hoverTime() const { return hover_; }
    //! The cursor line: "12.3 s", or with a second cursor Δt and the energy demand of every
    //! actuator and in total between the two (trapezoid on the full-resolution profile).
    QString cursorText() const;
    //! Energy demand [J] between the cursors: per actuator (layout order) and the total last.
    //! Empty without a second cursor.
    std::vector<std::pair<QString, double>> intervalEnergies() const;
    //! Readout of every visible series of a chart at time t: "Boom 45.2°" …
    QStringList readout(int chart, double t) const;

    // --- task windows -----------------------------------------------------------------------
    //! Shades the time windows of these tasks (0-based; every copy and cycle) in every chart.
    void setHighlightedTasks(const QList<int>& tasks);
    const QList<int>& highlightedTasks() const { return highlighted_; }
    //! The tasks active at time t [s] (0-based, plan order).
    QList<int> tasksAt(double t) const;

    // --- export -----------------------------------------------------------------------------
    //! Draws every shown chart, stacked, into `target` (re-laid out for its size).
    void render(QPainter* painter, const QRectF& target);
    //! The smallest image that holds every chart without scrolling [px].
    QSize minimumExportSize() const;
    //! Writes the stacked charts to a PNG or SVG file (by suffix) of `size` pixels.
    bool exportImage(const QString& path, QSize size, QString& error);
    //! The visible window as CSV (time, active tasks and every visible series at full
    //! resolution), in the core's CSV format (io::csvHeader names, io::formatCsvNumber).
    QString visibleRangeCsv(bool germanFormat) const;

    // --- introspection (tests, status) ------------------------------------------------------
    int chartCount() const;
    ChartKind chartKind(int chart) const;
    //! The left axis title, e.g. "Angle [°]".
    QString chartTitle(int chart) const;
    int seriesCount(int chart) const;
    QString seriesName(int chart, int series) const;
    //! CSV channel behind a series ("" for the legend entry that toggles the dashed series).
    QString seriesChannel(int chart, int series) const;
    bool isSeriesVisible(int chart, int series) const;
    //! Points on screen and their time extent [s] (min, max; 0, 0 if none).
    int seriesPointCount(int chart, int series) const;
    std::pair<double, double> seriesTimeExtent(int chart, int series) const;
    //! Range of a chart's time axis and of its left value axis.
    std::pair<double, double> axisTimeRange(int chart) const;
    std::pair<double, double> axisValueRange(int chart) const;
    //! The legend entry of a series was clicked: toggles it (as a mouse click on the legend).
    void toggleSeries(int chart, int series);
    //! The widget showing a chart (for mouse events in tests).
    QWidget* chartWidget(int chart) const;
    //! The plot rectangle of a chart in its widget's coordinates.
    QRectF plotArea(int chart) const;
    const ActuatorColours& colours() const { return colours_; }
    //! Time the last computation took to reach the charts on the GUI thread (decimation,
    //! series, axes; without painting) [ms].
    double lastUpdateMs() const { return lastUpdateMs_; }

    // --- actions (the main window puts them in its menus) ---------------------------------
    QAction* resetZoomAction() const { return resetZoom_; }
    QAction* horizontalZoomAction() const { return horizontalZoom_; }
    QAction* accelerationsAction() const { return accelerations_; }
    QAction* exportImageAction() const { return exportImage_; }
    QAction* copyCsvAction() const { return copyCsv_; }
    QAction* clearSecondCursorAction() const { return clearSecond_; }

public slots:
    //! Asks for a file and a size, then exports (the action's slot).
    void exportImageInteractively();
    //! Copies visibleRangeCsv() to the clipboard.
    void copyVisibleRangeCsv();

signals:
    void cursorTimeChanged(double t);
    void hoverTimeChanged(double t);
    void hoverLeft();
    void timeRangeChanged(double t0, double t1);
    //! The user clicked a chart at a time when these tasks were active.
    void tasksClicked(const QList<int>& tasks);
    //! The charts show the latest computation (after its data reached every series).
    void updated();
    //! A short note for the status bar.
    void statusMessage(const QString& text);
    //! A chart finished painting (for frame-time measurements).
    void painted(int chart);

protected:
    void changeEvent(QEvent* event) override;

private:
    friend class ChartView;
    struct Slot;
    struct SeriesDef;

    void computationChanged();
    //! (Re)creates the charts if the layout or the chart selection changed.
    void rebuild();
    void clearCharts();
    std::vector<std::pair<ChartKind, std::vector<SeriesDef>>> chartDefinitions() const;
    //! Decimates every visible series for the window and the plot width; fits the y axes.
    void refreshData();
    void refreshChart(Slot& s);
    void refreshCharts(const std::vector<Slot*>& charts);
    //! The axis ranges of a chart for the window and the data gathered by refreshCharts.
    struct Ranges {
        std::pair<double, double> x;
        std::pair<double, double> y[2];
        double xStep = 1;
        double yStep[2] = {1, 1};
        bool dense = false; //!< many samples per pixel
    };
    Ranges chartRanges(Slot& s, std::size_t samples);
    //! Axes (fitted to the data or as zoomed) and pens for the sample density.
    void applyRanges(Slot& s, const Ranges& r);
    void layoutChart(Slot& s, QSizeF size, bool last);
    void layoutCharts();
    QFont labelFont() const;
    QFont titleFont() const;
    //! The axis titles above the plot: the left one at the left, the right one at the right.
    void paintTitles(const Slot& s, QPainter* painter, double width) const;
    void applyPalette();
    void applyVisibility(Slot& s);
    //! Pens for a dense (decimated) or a sparse window: see refreshChart().
    void applyPens(Slot& s);
    //! Shown as far as the user's legend choice (or the default) goes.
    bool userVisible(const Slot& s, std::size_t i) const;
    //! Shown: the user's choice and that of the series it follows (a demand, the dashed group).
    bool effectiveVisible(const Slot& s, std::size_t i) const;
    void updateCursorLabel();
    //! "No charts: …" while there is nothing to chart.
    void updatePlaceholder();
    void repaintOverlays();
    //! Task windows per task, sorted by start (rebuilt with the computation).
    void buildTaskWindows();

    // Called by ChartView.
    void paintOverlay(int chart, QPainter* painter, bool interactive);
    void viewResized(int chart);
    void mouseHover(int chart, QPointF pos);
    void mouseLeft();
    void mouseClicked(int chart, QPointF pos, Qt::KeyboardModifiers modifiers);
    void rubberBand(int chart, QRectF rect);
    void panPixels(int chart, double dx);
    void wheel(int chart, QPointF pos, double steps);
    void contextMenu(int chart, QPointF pos, QPoint globalPos);
    void stepCursor(int direction, bool large);
    double timeAt(int chart, double x) const;
    double xAt(int chart, double t) const;
    std::size_t sampleAt(double t) const;

    PlanDocument* document_;
    std::shared_ptr<const Computation> computation_;
    ActuatorColours colours_;
    std::string signature_; //!< channel names + chart selection the charts were built for
    std::vector<std::unique_ptr<Slot>> slots_;
    //! Visibility the user chose with the legend, by "<chart kind>/<channel>".
    std::vector<std::pair<std::string, bool>> userVisibility_;
    std::vector<std::vector<std::pair<double, double>>> taskWindows_;

    double view0_ = 0;
    double view1_ = 1;
    bool zoomed_ = false;
    double cursor_ = 0;
    std::optional<double> second_;
    std::optional<double> hover_;
    int hoverChart_ = -1;
    QList<int> highlighted_;
    LoadQuantity load_ = LoadQuantity::Force;
    bool showAccel_ = false;
    bool exportCopy_ = false; //!< a panel laid out off screen for an image: no cursors, no shading
    double lastUpdateMs_ = 0;

    QToolBar* toolBar_;
    QComboBox* loadBox_;
    QScrollArea* scroll_;
    QWidget* stack_;
    QVBoxLayout* stackLayout_;
    QLabel* cursorLabel_;
    QLabel* placeholder_ = nullptr;
    QAction* resetZoom_;
    QAction* horizontalZoom_;
    QAction* accelerations_;
    QAction* exportImage_;
    QAction* copyCsv_;
    QAction* clearSecond_;
};

} // namespace lpg::ui
