#pragma once

// One chart of the chart panel on screen: a QChartView that hands mouse gestures to the panel
// (which owns the shared time window) and paints the panel's overlays — task windows, the
// cursors and the readout — over the chart. Internal to ui/charts/.

#include <QChartView>
#include <QPoint>

class QRubberBand;

namespace lpg::ui {

class ChartPanel;

class ChartView : public QChartView {
    Q_OBJECT

public:
    ChartView(ChartPanel* panel, int index, QChart* chart, QWidget* parent = nullptr);

    int index() const { return index_; }
    void setIndex(int index) { index_ = index; }

protected:
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    enum class Drag { None, Pending, Band, Pan };

    ChartPanel* panel_;
    int index_;
    Drag drag_ = Drag::None;
    QPoint pressPos_;
    QPoint lastPos_;
    QRubberBand* band_ = nullptr;
};

} // namespace lpg::ui
