#include "chartmouse.h"

#include "chartbackend.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QRubberBand>
#include <QWheelEvent>

namespace lpg::ui {

namespace {
constexpr int kDragThreshold = 4; // pixels before a press becomes a drag
}

ChartMouse::ChartMouse(ChartHost& host, int index, QWidget* view, QWidget* viewport)
    : host_(host)
    , index_(index)
    , view_(view)
    , viewport_(viewport) {}

bool ChartMouse::press(QMouseEvent* event) {
    pressPos_ = lastPos_ = event->position().toPoint();
    if (!host_.plotArea(index_).contains(event->position())) {
        // The legend and the axes: the scene's items take the click (legend markers toggle).
        drag_ = Drag::None;
        return true;
    }
    if (event->button() == Qt::MiddleButton ||
        (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier))) {
        drag_ = Drag::Pan;
        view_->setCursor(Qt::ClosedHandCursor);
    } else if (event->button() == Qt::LeftButton) {
        drag_ = Drag::Pending;
    }
    event->accept();
    return false;
}

bool ChartMouse::move(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    bool toChart = false;
    switch (drag_) {
    case Drag::None:
        host_.mouseHover(index_, event->position());
        toChart = true; // hover effects of the legend
        break;
    case Drag::Pending:
        if ((pos - pressPos_).manhattanLength() < kDragThreshold)
            break;
        drag_ = Drag::Band;
        if (!band_)
            band_ = new QRubberBand(QRubberBand::Rectangle, viewport_);
        band_->show();
        [[fallthrough]];
    case Drag::Band: {
        QRect r = QRect(pressPos_, pos).normalized();
        const QRect plot = host_.plotArea(index_).toRect();
        if (host_.horizontalZoomOnly()) {
            r.setTop(plot.top());
            r.setBottom(plot.bottom());
        }
        band_->setGeometry(r.intersected(plot.adjusted(0, 0, 1, 1)));
        host_.mouseHover(index_, event->position());
        break;
    }
    case Drag::Pan:
        host_.panPixels(index_, pos.x() - lastPos_.x());
        break;
    }
    lastPos_ = pos;
    return toChart;
}

bool ChartMouse::release(QMouseEvent* event) {
    if (drag_ == Drag::None)
        return true;
    const Drag drag = drag_;
    drag_ = Drag::None;
    view_->unsetCursor();
    if (drag == Drag::Band && band_) {
        band_->hide();
        host_.rubberBand(index_, QRectF(band_->geometry()));
    } else if (drag == Drag::Pending && event->button() == Qt::LeftButton) {
        host_.mouseClicked(index_, event->position(), event->modifiers());
    }
    event->accept();
    return false;
}

void ChartMouse::doubleClick(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        host_.doubleClicked(index_);
    event->accept();
}

void ChartMouse::wheel(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0)
        host_.wheel(index_, event->position(), steps);
    event->accept();
}

void ChartMouse::leave() {
    host_.mouseLeft();
}

void ChartMouse::contextMenu(QContextMenuEvent* event) {
    host_.contextMenu(index_, QPointF(event->pos()), event->globalPos());
    event->accept();
}

bool ChartMouse::key(QKeyEvent* event) {
    const bool large = event->modifiers() & Qt::ShiftModifier;
    switch (event->key()) {
    case Qt::Key_Left:
        host_.stepCursor(-1, large);
        break;
    case Qt::Key_Right:
        host_.stepCursor(1, large);
        break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        host_.zoomAboutCursor(0.5);
        break;
    case Qt::Key_Minus:
        host_.zoomAboutCursor(2.0);
        break;
    default:
        return false;
    }
    event->accept();
    return true;
}

} // namespace lpg::ui
