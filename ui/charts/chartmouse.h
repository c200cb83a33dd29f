#pragma once

// The mouse and keyboard on one chart, whatever draws it: drag = rubber band (time only in
// horizontal-zoom mode), middle or Ctrl+drag = pan, click = cursor, Shift+click = second
// cursor, double-click = reset zoom, wheel = zoom about the mouse, arrows = step the cursor,
// + and − = zoom about the cursor, right click = menu. A press outside the plot (legend, axes)
// belongs to the chart. The backend's view hands its events here and passes on those this
// returns true for.

#include <QPoint>

class QContextMenuEvent;
class QKeyEvent;
class QMouseEvent;
class QRubberBand;
class QWheelEvent;
class QWidget;

namespace lpg::ui {

class ChartHost;

class ChartMouse {
public:
    //! Gestures on `view` (the cursor shape) and its `viewport` (the rubber band).
    ChartMouse(ChartHost& host, int index, QWidget* view, QWidget* viewport);

    //! True: the chart gets the event (a press outside the plot, a move without a drag, a
    //! release after such a press); it is accepted here otherwise.
    bool press(QMouseEvent* event);
    bool move(QMouseEvent* event);
    bool release(QMouseEvent* event);
    void doubleClick(QMouseEvent* event);
    void wheel(QWheelEvent* event);
    void leave();
    void contextMenu(QContextMenuEvent* event);
    //! False: not a chart key, the chart gets it.
    bool key(QKeyEvent* event);

private:
    enum class Drag { None, Pending, Band, Pan };

    ChartHost& host_;
    int index_;
    QWidget* view_;
    QWidget* viewport_;
    Drag drag_ = Drag::None;
    QPoint pressPos_;
    QPoint lastPos_;
    QRubberBand* band_ = nullptr;
};

} // namespace lpg::ui
