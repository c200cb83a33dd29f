#include "ensembleplot.h"

#include "charts/chartlayout.h"

#include <QLocale>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lpg::ui {

namespace {

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    bool valid() const { return lo <= hi; }
};

//! Tick values of a nice step covering [lo, hi].
QList<double> ticks(double lo, double hi, double count, double& step, double minStep = 0) {
    step = std::max(minStep, ChartLayout::niceStep(hi - lo, count));
    QList<double> out;
    for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
        out << (std::fabs(t) < step * 1e-9 ? 0.0 : t);
    return out;
}

QString tickText(double v, double step) {
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
    return QLocale().toString(v, 'f', decimals);
}

} // namespace

EnsemblePlot::EnsemblePlot(QWidget* parent)
    : QWidget(parent) {
    setMinimumSize(minimumSizeHint());
}

void EnsemblePlot::setAxisTitles(const QString& x, const QString& y) {
    xTitle_ = x;
    yTitle_ = y;
    update();
}

void EnsemblePlot::setEmptyText(const QString& text) {
    empty_ = text;
    update();
}

void EnsemblePlot::clear() {
    lines_.clear();
    bands_.clear();
    bars_ = Bars{};
    update();
}

void EnsemblePlot::addLine(Line line) {
    lines_ << std::move(line);
    update();
}

void EnsemblePlot::addBand(Band band) {
    bands_ << std::move(band);
    update();
}

void EnsemblePlot::setBars(Bars bars) {
    bars_ = std::move(bars);
    update();
}

bool EnsemblePlot::isEmpty() const {
    const bool noLine =
        std::all_of(lines_.begin(), lines_.end(), [](const Line& l) { return l.points.isEmpty(); });
    return noLine && bands_.isEmpty() && bars_.counts.isEmpty();
}

void EnsemblePlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    p.fillRect(rect(), pal.base());
    const QFontMetrics fm(font());
    if (isEmpty()) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, empty_);
        return;
    }
    // Data ranges; y always includes 0 (demand, counts).
    Range x, y;
    y.add(0);
    for (const Line& l : lines_)
        for (const QPointF& pt : l.points)
            x.add(pt.x()), y.add(pt.y());
    for (const Band& b : bands_)
        for (int i = 0; i < b.x.size(); ++i) {
            x.add(b.x[i]);
            y.add(b.lower.value(i));
            y.add(b.upper.value(i));
        }
    if (!bars_.counts.isEmpty()) {
        x.add(bars_.x0);
        x.add(bars_.x0 + bars_.width * static_cast<double>(bars_.counts.size()));
        for (int c : bars_.counts)
            y.add(c);
    }
    if (!x.valid())
        return;
    if (x.hi - x.lo < 1e-12)
        x.lo -= 0.5, x.hi += 0.5;
    if (y.hi - y.lo < 1e-12)
        y.hi = y.lo + 1;
    y.hi += (y.hi - y.lo) * 0.05;

    // Layout: legend on top, y labels and title left, x labels and title below.
    const int lh = fm.height();
    double yStep = 1;
    // A histogram's counts have whole ticks.
    const QList<double> yTicks =
        ticks(y.lo, y.hi, std::max(2.0, (height() - 4.0 * lh) / (2.0 * lh)), yStep,
              bars_.counts.isEmpty() ? 0.0 : 1.0);
    int labelWidth = 0;
    for (double t : yTicks)
        labelWidth = std::max(labelWidth, fm.horizontalAdvance(tickText(t, yStep)));
    const QRectF plot(QPointF(lh + 10 + labelWidth, 1.8 * lh),
                      QPointF(width() - 12.0, height() - 2.6 * lh));
    if (plot.width() < 20 || plot.height() < 20)
        return;
    auto px = [&](double v) { return plot.left() + (v - x.lo) / (x.hi - x.lo) * plot.width(); };
    auto py = [&](double v) { return plot.bottom() - (v - y.lo) / (y.hi - y.lo) * plot.height(); };

    // Grid, ticks, labels.
    double xStep = 1;
    const QList<double> xTicks = ticks(x.lo, x.hi, std::max(2.0, plot.width() / 80), xStep);
    QColor grid = pal.color(QPalette::Mid);
    grid.setAlpha(90);
    p.setPen(QPen(grid, 1));
    for (double t : yTicks)
        p.drawLine(QPointF(plot.left(), py(t)), QPointF(plot.right(), py(t)));
    for (double t : xTicks)
        p.drawLine(QPointF(px(t), plot.top()), QPointF(px(t), plot.bottom()));
    p.setPen(pal.color(QPalette::Text));
    for (double t : yTicks)
        p.drawText(QRectF(plot.left() - labelWidth - 6, py(t) - lh / 2.0, labelWidth, lh),
                   Qt::AlignRight | Qt::AlignVCenter, tickText(t, yStep));
    for (double t : xTicks)
        p.drawText(QRectF(px(t) - 40, plot.bottom() + 2, 80, lh), Qt::AlignHCenter | Qt::AlignTop,
                   tickText(t, xStep));
    p.drawText(QRectF(plot.left(), plot.bottom() + lh + 2, plot.width(), lh), Qt::AlignCenter,
               xTitle_);
    p.save();
    p.translate(2, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, 0, plot.height(), lh), Qt::AlignCenter, yTitle_);
    p.restore();
    p.setPen(QPen(pal.color(QPalette::Text), 1));
    p.drawRect(plot);

    p.setClipRect(plot);
    // Bars, bands, lines.
    if (!bars_.counts.isEmpty()) {
        QColor fill = bars_.colour;
        fill.setAlpha(170);
        for (int i = 0; i < bars_.counts.size(); ++i) {
            const double a = bars_.x0 + bars_.width * i;
            const QRectF r(QPointF(px(a), py(bars_.counts[i])),
                           QPointF(px(a + bars_.width), py(0)));
            p.fillRect(r.adjusted(0.5, 0, -0.5, 0), fill);
            p.setPen(QPen(bars_.colour.darker(130), 1));
            p.drawRect(r.adjusted(0.5, 0, -0.5, 0));
        }
    }
    for (const Band& b : bands_) {
        QPainterPath path;
        for (int i = 0; i < b.x.size(); ++i) {
            const QPointF pt(px(b.x[i]), py(b.upper.value(i)));
            i == 0 ? path.moveTo(pt) : path.lineTo(pt);
        }
        for (int i = static_cast<int>(b.x.size()) - 1; i >= 0; --i)
            path.lineTo(px(b.x[i]), py(b.lower.value(i)));
        path.closeSubpath();
        QColor fill = b.colour;
        fill.setAlpha(70);
        p.fillPath(path, fill);
    }
    for (const Line& l : lines_) {
        QPainterPath path;
        for (int i = 0; i < l.points.size(); ++i) {
            const QPointF pt(px(l.points[i].x()), py(l.points[i].y()));
            i == 0 ? path.moveTo(pt) : path.lineTo(pt);
        }
        p.setPen(QPen(l.colour, 1.6, l.style));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
    }
    p.setClipping(false);

    // Legend: one entry per named series, on the line above the plot.
    double lx = plot.left();
    auto entry = [&](const QString& name, const QColor& c, bool filled, Qt::PenStyle style) {
        if (name.isEmpty())
            return;
        const QRectF swatch(lx, 0.4 * lh, 18, 0.8 * lh);
        if (filled) {
            QColor f = c;
            f.setAlpha(110);
            p.fillRect(swatch, f);
        } else {
            p.setPen(QPen(c, 2, style));
            p.drawLine(QPointF(swatch.left(), swatch.center().y()),
                       QPointF(swatch.right(), swatch.center().y()));
        }
        p.setPen(pal.color(QPalette::Text));
        p.drawText(QPointF(lx + 22, 0.4 * lh + fm.ascent()), name);
        lx += 22 + fm.horizontalAdvance(name) + 14;
    };
    for (const Band& b : bands_)
        entry(b.name, b.colour, true, Qt::SolidLine);
    for (const Line& l : lines_)
        entry(l.name, l.colour, false, l.style);
    if (!bars_.counts.isEmpty())
        entry(bars_.name, bars_.colour, true, Qt::SolidLine);
}

} // namespace lpg::ui
