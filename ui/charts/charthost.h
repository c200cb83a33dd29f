#pragma once

// What a chart on screen reports to the chart panel, whatever draws it: painting, size,
// legend clicks, and the mouse and keyboard gestures ChartMouse makes of its events.

#include <QPoint>
#include <QPointF>
#include <QRectF>

class QPainter;

namespace lpg::ui {

//! What a chart on screen reports: painting, size, legend clicks and the mouse and keyboard
//! gestures (ChartMouse turns events into these). `chart` is the chart's index.
class ChartHost {
public:
    virtual ~ChartHost() = default;

    //! Paints over the chart, after the series (widget coordinates).
    virtual void paintOverlay(int chart, QPainter* painter) = 0;
    //! The chart finished painting.
    virtual void chartPainted(int chart) = 0;
    virtual void chartResized(int chart) = 0;
    //! The legend entry of a series was clicked.
    virtual void legendClicked(int chart, int series) = 0;

    //! The plot rectangle in the chart widget's coordinates.
    virtual QRectF plotArea(int chart) const = 0;
    virtual bool horizontalZoomOnly() const = 0;
    virtual void mouseHover(int chart, QPointF pos) = 0;
    virtual void mouseLeft() = 0;
    virtual void mouseClicked(int chart, QPointF pos, Qt::KeyboardModifiers modifiers) = 0;
    virtual void rubberBand(int chart, QRectF rect) = 0;
    virtual void panPixels(int chart, double dx) = 0;
    virtual void wheel(int chart, QPointF pos, double steps) = 0;
    virtual void doubleClicked(int chart) = 0;
    virtual void contextMenu(int chart, QPointF pos, QPoint globalPos) = 0;
    //! Arrow keys: the cursor a sample (or, large, 1/50 of the window) left or right.
    virtual void stepCursor(int direction, bool large) = 0;
    //! + and −: zoom the time axis about the cursor.
    virtual void zoomAboutCursor(double factor) = 0;
};

} // namespace lpg::ui
