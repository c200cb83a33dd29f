#pragma once

// The chart panel: stacked charts of the latest computation on one shared time axis — joint
// positions, joint velocities (accelerations on demand), actuator forces / pressures / torques
// and the power demand with its total and the recoverable power (dashed); with a powertrain,
// the first variant's pump pressure and flow, prime-mover power and fuel rate or state of
// charge after them (ChartLayout::powertrainCharts).
//
// The panel coordinates; the parts are in ui/charts/: ChartLayout (pure: which series in
// which chart, pens, axis ranges and ticks, chart geometry), TimeWindow (pure: the shared time
// window and the cursors), ChartStack (the charts on screen), ChartData (the decimated
// points), ChartOverlay (task windows, cursors and readout painted over the plot), ChartMouse
// (the gestures), ChartExport (PNG, SVG, CSV) and the chart backend (chartbackend.h), the one
// seam to Qt Charts (Qt Graphs will replace it): the rest of the application sees times,
// series names and images. The charts draw a min/max decimated view (lpg::decimateMinMax) of
// the full-resolution profile, recomputed for the visible window and the plot width on every
// computation, zoom and resize; readouts, energies and the CSV of the visible range read the
// full-resolution columns (profilequery.h). Nothing here computes physics: values are the
// profile's, scaled by ChannelSpec::scale for display.
//
// Mouse: drag = rubber-band zoom (time only in horizontal-zoom mode), wheel = zoom time about
// the mouse, middle or Ctrl+drag = pan, double-click = reset zoom, click = move the cursor
// (and select the tasks active then), Shift+click = second cursor (Δt and energies), right
// click = menu. Every chart shares the time window; legend entries toggle their series.

#include "actuatorcolours.h"
#include "charts/chartbackend.h"
#include "charts/chartlayout.h"
#include "charts/chartoverlay.h"
#include "charts/chartstack.h"
#include "charts/timewindow.h"

#include "profile/profilequery.h"

#include <QList>
#include <QWidget>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QPainter;
class QScrollArea;
class QToolBar;
class QVBoxLayout;

namespace lpg {
struct Computation;
}

namespace lpg::ui {

class PlanDocument;

class ChartPanel : public QWidget, private ChartHost {
    Q_OBJECT

public:
    //! What the load chart shows.
    using LoadQuantity = lpg::ui::LoadQuantity;
    //! The kinds of chart, top to bottom.
    using ChartKind = lpg::ui::ChartKind;

    explicit ChartPanel(PlanDocument* document, QWidget* parent = nullptr);
    ~ChartPanel() override;

    // --- time window (shared by every chart) ------------------------------------------------
    double viewStart() const { return window_.start(); } //!< [s]
    double viewEnd() const { return window_.end(); }     //!< [s]
    //! End of the computed plan [s] (0 without a profile).
    double planEnd() const { return window_.planEnd(); }
    //! Shows [t0, t1] in every chart (clamped to the plan); the y axes fit the window.
    void setTimeRange(double t0, double t1);
    void resetZoom();
    bool isZoomed() const { return window_.isZoomed(); }
    //! Rubber band and wheel change only the time axis (the y axes keep fitting the data).
    void setHorizontalZoomOnly(bool on);
    bool horizontalZoomOnly() const override { return window_.horizontalOnly(); }
    //! Zooms the time axis by `factor` (< 1 = in) about time `t` [s].
    void zoomTime(double t, double factor);

    // --- what is shown ----------------------------------------------------------------------
    void setLoadQuantity(LoadQuantity q);
    LoadQuantity loadQuantity() const { return load_; }
    void setAccelerationsVisible(bool on);
    bool accelerationsVisible() const { return showAccel_; }

    // --- cursors ----------------------------------------------------------------------------
    //! The cursor [s]: the pose view shows this time; clicks and the plan check move it.
    double cursorTime() const { return window_.cursor(); }
    void setCursorTime(double t);
    //! Moves the cursor and, if it is outside the window, pans the window to show it.
    void showTime(double t);
    //! The second cursor [s] for Δt and the energies between the two; none by default.
    std::optional<double> secondCursorTime() const { return window_.second(); }
    void setSecondCursorTime(std::optional<double> t);
    //! The time under the mouse, while it is over a chart.
    std::optional<double> hoverTime() const { return window_.hover(); }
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

    // --- ensemble -----------------------------------------------------------------------------
    //! Draws an ensemble's P5–P95 band and P50 of the total demand over the power chart (the
    //! ensemble dock's time bands, variability.md §3); nullopt removes it.
    void setEnsembleBand(std::optional<ChartOverlay::Band> band);
    const std::optional<ChartOverlay::Band>& ensembleBand() const { return ensembleBand_; }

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
    QRectF plotArea(int chart) const override;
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
    void computationChanged();
    //! (Re)creates the charts if the layout or the chart selection changed.
    void rebuild();
    //! Decimates every visible series for the window and the plot width; fits the y axes.
    void refreshData();
    void updateCursorLabel();
    //! "No charts: …" while there is nothing to chart.
    void updatePlaceholder();
    //! The window changed: new data for every chart, and the signal.
    void windowChanged();
    double timeAt(int chart, double x) const;

    // ChartHost: the chart backends report here.
    void paintOverlay(int chart, QPainter* painter) override;
    void chartPainted(int chart) override;
    void chartResized(int chart) override;
    void legendClicked(int chart, int series) override;
    void mouseHover(int chart, QPointF pos) override;
    void mouseLeft() override;
    void mouseClicked(int chart, QPointF pos, Qt::KeyboardModifiers modifiers) override;
    void rubberBand(int chart, QRectF rect) override;
    void panPixels(int chart, double dx) override;
    void wheel(int chart, QPointF pos, double steps) override;
    void doubleClicked(int chart) override;
    void contextMenu(int chart, QPointF pos, QPoint globalPos) override;
    void stepCursor(int direction, bool large) override;
    void zoomAboutCursor(double factor) override;

    PlanDocument* document_;
    std::shared_ptr<const Computation> computation_;
    ActuatorColours colours_;
    std::string signature_;   //!< channel names + chart selection the charts were built for
    TaskWindows taskWindows_; //!< rebuilt with the computation
    TimeWindow window_;

    QList<int> highlighted_;
    std::optional<ChartOverlay::Band> ensembleBand_;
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
    std::unique_ptr<ChartStack> charts_; //!< the charts in stack_
};

} // namespace lpg::ui
