#include "chartview.h"

#include "chartpanel.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QRubberBand>
#include <QWheelEvent>

#include <cmath>

namespace lpg::ui {

namespace {
constexpr int kDragThreshold = 4; // pixels before a press becomes a drag
}

ChartView::ChartView(ChartPanel* panel, int index, QChart* chart, QWidget* parent)
    : QChartView(chart, parent)
    , panel_(panel)
    , index_(index) {
    setRubberBand(QChartView::NoRubberBand); // the panel zooms every chart together
    setRenderHint(QPainter::Antialiasing);
    setMouseTracking(true);
    setFocusPolicy(Qt::ClickFocus);
    setFrameShape(QFrame::NoFrame);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // The overlays change with every mouse move; the series do not.
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
}

void ChartView::drawForeground(QPainter* painter, const QRectF& rect) {
    QChartView::drawForeground(painter, rect);
    panel_->paintOverlay(index_, painter, !panel_->exportCopy_);
}

void ChartView::paintEvent(QPaintEvent* event) {
    QChartView::paintEvent(event);
    emit panel_->painted(index_);
}

void ChartView::resizeEvent(QResizeEvent* event) {
    QChartView::resizeEvent(event);
    panel_->viewResized(index_);
}

void ChartView::mousePressEvent(QMouseEvent* event) {
    pressPos_ = lastPos_ = event->position().toPoint();
    if (!panel_->plotArea(index_).contains(event->position())) {
        // The legend and the axes: the scene's items take the click (legend markers toggle).
        drag_ = Drag::None;
        QChartView::mousePressEvent(event);
        return;
    }
    if (event->button() == Qt::MiddleButton ||
        (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier))) {
        drag_ = Drag::Pan;
        setCursor(Qt::ClosedHandCursor);
    } else if (event->button() == Qt::LeftButton) {
        drag_ = Drag::Pending;
    }
    event->accept();
}

void ChartView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    switch (drag_) {
    case Drag::None:
        panel_->mouseHover(index_, event->position());
        QChartView::mouseMoveEvent(event); // hover effects of the legend
        break;
    case Drag::Pending:
        if ((pos - pressPos_).manhattanLength() < kDragThreshold)
            break;
        drag_ = Drag::Band;
        if (!band_)
            band_ = new QRubberBand(QRubberBand::Rectangle, viewport());
        band_->show();
        [[fallthrough]];
    case Drag::Band: {
        QRect r = QRect(pressPos_, pos).normalized();
        const QRect plot = panel_->plotArea(index_).toRect();
        if (panel_->horizontalZoomOnly()) {
            r.setTop(plot.top());
            r.setBottom(plot.bottom());
        }
        band_->setGeometry(r.intersected(plot.adjusted(0, 0, 1, 1)));
        panel_->mouseHover(index_, event->position());
        break;
    }
    case Drag::Pan:
        panel_->panPixels(index_, pos.x() - lastPos_.x());
        break;
    }
    lastPos_ = pos;
    event->accept();
}

void ChartView::mouseReleaseEvent(QMouseEvent* event) {
    if (drag_ == Drag::None) {
        QChartView::mouseReleaseEvent(event);
        return;
    }
    const Drag drag = drag_;
    drag_ = Drag::None;
    unsetCursor();
    if (drag == Drag::Band && band_) {
        band_->hide();
        panel_->rubberBand(index_, QRectF(band_->geometry()));
    } else if (drag == Drag::Pending && event->button() == Qt::LeftButton) {
        panel_->mouseClicked(index_, event->position(), event->modifiers());
    }
    event->accept();
}

void ChartView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        panel_->resetZoom();
    event->accept();
}

void ChartView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0)
        panel_->wheel(index_, event->position(), steps);
    event->accept();
}

void ChartView::leaveEvent(QEvent* event) {
    QChartView::leaveEvent(event);
    panel_->mouseLeft();
}

void ChartView::contextMenuEvent(QContextMenuEvent* event) {
    panel_->contextMenu(index_, QPointF(event->pos()), event->globalPos());
    event->accept();
}

void ChartView::keyPressEvent(QKeyEvent* event) {
    const bool large = event->modifiers() & Qt::ShiftModifier;
    switch (event->key()) {
    case Qt::Key_Left:
        panel_->stepCursor(-1, large);
        break;
    case Qt::Key_Right:
        panel_->stepCursor(1, large);
        break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        panel_->zoomTime(panel_->cursorTime(), 0.5);
        break;
    case Qt::Key_Minus:
        panel_->zoomTime(panel_->cursorTime(), 2.0);
        break;
    default:
        QChartView::keyPressEvent(event);
        return;
    }
    event->accept();
}

} // namespace lpg::ui
