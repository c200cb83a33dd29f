// The chart backend on Qt Charts (chartbackend.h): the only file of LPG that includes Qt
// Charts. A QChartView per chart with the series of its ChartDef, a time axis and one or two
// value axes with dynamic ticks, a legend placed by the panel; the view hands its mouse and
// keyboard events to ChartMouse and paints the panel's overlay in the foreground.

#include "chartbackend.h"
#include "chartmouse.h"

#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QMouseEvent>
#include <QPointer>
#include <QValueAxis>

#include <vector>

namespace lpg::ui {

namespace {

//! One chart on screen: a QChartView that hands mouse gestures to ChartMouse (the panel owns
//! the shared time window) and paints the panel's overlays over the chart.
class ChartView : public QChartView {
    Q_OBJECT

public:
    ChartView(ChartHost& host, int index, QChart* chart, QWidget* parent)
        : QChartView(chart, parent)
        , host_(host)
        , index_(index)
        , mouse_(host, index, this, viewport()) {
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

protected:
    void drawForeground(QPainter* painter, const QRectF& rect) override {
        QChartView::drawForeground(painter, rect);
        host_.paintOverlay(index_, painter);
    }
    void paintEvent(QPaintEvent* event) override {
        QChartView::paintEvent(event);
        host_.chartPainted(index_);
    }
    void resizeEvent(QResizeEvent* event) override {
        QChartView::resizeEvent(event);
        host_.chartResized(index_);
    }
    void mousePressEvent(QMouseEvent* event) override {
        if (mouse_.press(event))
            QChartView::mousePressEvent(event);
    }
    void mouseMoveEvent(QMouseEvent* event) override {
        if (mouse_.move(event))
            QChartView::mouseMoveEvent(event);
        event->accept();
    }
    void mouseReleaseEvent(QMouseEvent* event) override {
        if (mouse_.release(event))
            QChartView::mouseReleaseEvent(event);
    }
    void mouseDoubleClickEvent(QMouseEvent* event) override { mouse_.doubleClick(event); }
    void wheelEvent(QWheelEvent* event) override { mouse_.wheel(event); }
    void leaveEvent(QEvent* event) override {
        QChartView::leaveEvent(event);
        mouse_.leave();
    }
    void contextMenuEvent(QContextMenuEvent* event) override { mouse_.contextMenu(event); }
    void keyPressEvent(QKeyEvent* event) override {
        if (!mouse_.key(event))
            QChartView::keyPressEvent(event);
    }

private:
    ChartHost& host_;
    int index_;
    ChartMouse mouse_;
};

class QtChartsBackend : public ChartBackend {
public:
    QtChartsBackend(ChartHost& host, int index, const ChartDef& def, int minimumHeight,
                    QWidget* parent);
    ~QtChartsBackend() override { delete view_.data(); } // owns the chart

    QWidget* widget() const override { return view_; }
    QSizeF viewportSize() const override { return view_->viewport()->size(); }
    QSizeF chartSize() const override { return chart_->size(); }
    QRectF plotArea() const override { return chart_->plotArea(); }
    void setMinimumHeight(int height) override {
        chart_->setMinimumSize(QSizeF(200, height));
        view_->setMinimumHeight(height);
    }
    void update() override { view_->viewport()->update(); }

    void setStyle(const ChartStyle& style) override;
    void setGeometry(const ChartLayout::Geometry& geometry, bool timeLabels,
                     const QString& timeTitle) override;
    void setAntialiasing(bool on) override { view_->setRenderHint(QPainter::Antialiasing, on); }

    void setSeriesPen(std::size_t series, const QPen& pen) override { lines_[series]->setPen(pen); }
    void setSeriesVisible(std::size_t series, bool visible, bool legend, bool lit,
                          const QColor& text, const QColor& dim) override;
    bool isSeriesShown(std::size_t series) const override { return lines_.at(series)->isVisible(); }
    int pointCount(std::size_t series) const override {
        return static_cast<int>(lines_.at(series)->count());
    }
    void clearPoints(std::size_t series) override { lines_[series]->clear(); }
    void setPoints(std::size_t series, const QList<QPointF>& points) override {
        lines_[series]->replace(points);
    }

    void setTimeAxis(std::pair<double, double> range, double step, const QString& format) override {
        x_->setRange(range.first, range.second);
        x_->setTickInterval(step);
        x_->setLabelFormat(format);
    }
    std::pair<double, double> timeAxis() const override { return {x_->min(), x_->max()}; }
    bool hasValueAxis(int axis) const override { return y_[axis] != nullptr; }
    void setValueAxis(int axis, std::pair<double, double> range, double step, const QString& format,
                      bool visible) override;
    std::pair<double, double> valueAxis(int axis) const override {
        return y_[axis] ? std::make_pair(y_[axis]->min(), y_[axis]->max())
                        : std::make_pair(0.0, 0.0);
    }
    bool isValueAxisVisible(int axis) const override { return y_[axis] && y_[axis]->isVisible(); }

private:
    QChart* chart_;
    QPointer<ChartView> view_;
    QValueAxis* x_ = nullptr;
    QValueAxis* y_[2] = {nullptr, nullptr};
    std::vector<QLineSeries*> lines_;
};

QtChartsBackend::QtChartsBackend(ChartHost& host, int index, const ChartDef& def, int minimumHeight,
                                 QWidget* parent)
    : chart_(new QChart) {
    chart_->setAnimationOptions(QChart::NoAnimation);
    chart_->setBackgroundRoundness(0);
    chart_->setMargins(QMargins(0, 0, 0, 0));
    chart_->layout()->setContentsMargins(0, 0, 0, 0);
    chart_->setLocalizeNumbers(true);
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator); // "1000", as everywhere in LPG
    chart_->setLocale(locale);
    // QChartView takes its minimum size from the chart's (legend, axes, a plot area):
    // explicit here, so four charts fit a small window before the stack scrolls.
    chart_->setMinimumSize(QSizeF(200, minimumHeight));
    QLegend* legend = chart_->legend();
    legend->detachFromChart();
    legend->setAlignment(Qt::AlignTop);
    legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
    legend->setBackgroundVisible(false);
    legend->setShowToolTips(true);

    x_ = new QValueAxis;
    x_->setTickType(QValueAxis::TicksDynamic);
    x_->setTickAnchor(0);
    x_->setMinorTickCount(0);
    chart_->addAxis(x_, Qt::AlignBottom);
    for (int a = 0; a < 2; ++a) {
        if (def.units[a].isEmpty())
            continue;
        y_[a] = new QValueAxis;
        y_[a]->setTickType(QValueAxis::TicksDynamic);
        y_[a]->setTickAnchor(0);
        y_[a]->setMinorTickCount(0);
        if (a == 1)
            y_[a]->setGridLineVisible(false);
        chart_->addAxis(y_[a], a == 0 ? Qt::AlignLeft : Qt::AlignRight);
    }
    for (const SeriesDef& d : def.series) {
        auto* line = new QLineSeries;
        line->setName(d.name);
        chart_->addSeries(line);
        line->attachAxis(x_);
        line->attachAxis(y_[d.axis] ? y_[d.axis] : y_[0]);
        lines_.push_back(line);
    }
    for (std::size_t i = 0; i < lines_.size(); ++i) {
        const auto markers = legend->markers(lines_[i]);
        for (QLegendMarker* m : markers)
            QObject::connect(m, &QLegendMarker::clicked, m,
                             [&host, index, i] { host.legendClicked(index, static_cast<int>(i)); });
    }
    view_ = new ChartView(host, index, chart_, parent);
    view_->setMinimumHeight(minimumHeight);
}

void QtChartsBackend::setStyle(const ChartStyle& style) {
    chart_->setBackgroundBrush(style.base);
    chart_->setBackgroundPen(Qt::NoPen);
    chart_->setPlotAreaBackgroundVisible(false);
    view_->setBackgroundBrush(style.base);
    chart_->legend()->setLabelColor(style.text);
    chart_->legend()->setFont(style.labelFont);
    for (QValueAxis* axis : {x_, y_[0], y_[1]}) {
        if (!axis)
            continue;
        axis->setLabelsColor(style.text);
        axis->setLabelsFont(style.labelFont);
        axis->setTitleBrush(style.text);
        axis->setTitleFont(style.labelFont);
        axis->setLinePenColor(style.axisLine);
        axis->setGridLineColor(style.grid);
    }
}

void QtChartsBackend::setGeometry(const ChartLayout::Geometry& geometry, bool timeLabels,
                                  const QString& timeTitle) {
    chart_->legend()->setGeometry(geometry.legend);
    chart_->legend()->update();
    chart_->setPlotArea(geometry.plot);
    x_->setLabelsVisible(timeLabels);
    x_->setTitleText(timeTitle);
    chart_->layout()->activate();
}

void QtChartsBackend::setSeriesVisible(std::size_t series, bool visible, bool legend, bool lit,
                                       const QColor& text, const QColor& dim) {
    QLineSeries* line = lines_[series];
    line->setVisible(visible);
    for (QLegendMarker* m : chart_->legend()->markers(line)) {
        m->setVisible(legend);
        m->setLabelBrush(lit ? text : dim);
        QPen pen = line->pen();
        QColor c = pen.color();
        c.setAlphaF(lit ? 1.0f : 0.3f);
        pen.setColor(c);
        m->setPen(pen);
        m->setBrush(c);
    }
}

void QtChartsBackend::setValueAxis(int axis, std::pair<double, double> range, double step,
                                   const QString& format, bool visible) {
    QValueAxis* y = y_[axis];
    if (!y)
        return;
    y->setRange(range.first, range.second);
    y->setTickInterval(step);
    y->setLabelFormat(format);
    y->setVisible(visible);
}

} // namespace

std::unique_ptr<ChartBackend> createChartBackend(ChartHost& host, int index, const ChartDef& def,
                                                 int minimumHeight, QWidget* parent) {
    return std::make_unique<QtChartsBackend>(host, index, def, minimumHeight, parent);
}

} // namespace lpg::ui

#include "qtchartsbackend.moc"
