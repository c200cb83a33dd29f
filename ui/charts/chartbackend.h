#pragma once

// The seam to the charting library: one chart on screen as the chart panel drives it (it
// reports back to a ChartHost). The panel decides everything (ChartLayout: series, pens, ranges,
// geometry; TimeWindow: the window and the cursors; ChartOverlay: what is painted over the
// plot; ChartMouse: the gestures); a backend only draws. qtchartsbackend.cpp implements it
// and is the only file that knows Qt Charts: a move to Qt Graphs is another implementation
// of createChartBackend().

#include "charthost.h"
#include "chartlayout.h"

#include <QColor>
#include <QFont>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <memory>
#include <utility>

class QWidget;

namespace lpg::ui {

//! Colours and fonts of a chart, from the palette.
struct ChartStyle {
    QColor base;     //!< background
    QColor text;     //!< legend, tick labels, axis titles
    QColor grid;     //!< grid lines
    QColor axisLine; //!< axis lines
    QFont labelFont; //!< legend, tick labels, axis titles
};

//! One chart on screen: the series of a ChartDef (in its order) on a time axis and one or two
//! value axes, a legend with an entry per series that has one, and the panel's overlay.
class ChartBackend {
public:
    virtual ~ChartBackend() = default;

    //! The widget showing the chart (for the panel's layout, rendering and tests).
    virtual QWidget* widget() const = 0;
    //! The size the chart is laid out in.
    virtual QSizeF viewportSize() const = 0;
    //! The chart's own size (the width the axis titles are drawn across).
    virtual QSizeF chartSize() const = 0;
    //! The plot rectangle in widget coordinates.
    virtual QRectF plotArea() const = 0;
    virtual void setMinimumHeight(int height) = 0;
    //! Repaints the overlay.
    virtual void update() = 0;

    virtual void setStyle(const ChartStyle& style) = 0;
    //! Places legend and plot; the time axis has labels and `timeTitle` on the bottom chart.
    virtual void setGeometry(const ChartLayout::Geometry& geometry, bool timeLabels,
                             const QString& timeTitle) = 0;
    virtual void setAntialiasing(bool on) = 0;

    virtual void setSeriesPen(std::size_t series, const QPen& pen) = 0;
    //! Shows or hides a series; its legend entry (`legend`: it has one) in `text` when `lit`,
    //! else in `dim` with a faded marker.
    virtual void setSeriesVisible(std::size_t series, bool visible, bool legend, bool lit,
                                  const QColor& text, const QColor& dim) = 0;
    //! Shown on screen.
    virtual bool isSeriesShown(std::size_t series) const = 0;
    virtual int pointCount(std::size_t series) const = 0;
    virtual void clearPoints(std::size_t series) = 0;
    virtual void setPoints(std::size_t series, const QList<QPointF>& points) = 0;

    virtual void setTimeAxis(std::pair<double, double> range, double step,
                             const QString& format) = 0;
    virtual std::pair<double, double> timeAxis() const = 0;
    //! The chart has value axis 0 (left) or 1 (right): its ChartDef has a unit for it.
    virtual bool hasValueAxis(int axis) const = 0;
    virtual void setValueAxis(int axis, std::pair<double, double> range, double step,
                              const QString& format, bool visible) = 0;
    virtual std::pair<double, double> valueAxis(int axis) const = 0;
    virtual bool isValueAxisVisible(int axis) const = 0;
};

//! A chart for `def` in `parent`, reporting to `host` as chart `index`, at least
//! `minimumHeight` pixels high.
std::unique_ptr<ChartBackend> createChartBackend(ChartHost& host, int index, const ChartDef& def,
                                                 int minimumHeight, QWidget* parent);

} // namespace lpg::ui
