#include "chartoverlay.h"

#include "timewindow.h"

#include "profile/profilequery.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <limits>

namespace lpg::ui {

bool ChartOverlay::isDark(const QPalette& palette) {
    return palette.color(QPalette::Base).lightness() < 128;
}

QColor ChartOverlay::shadeColour(const QPalette& palette) {
    QColor shade = palette.color(QPalette::Highlight);
    shade.setAlpha(isDark(palette) ? 80 : 55);
    return shade;
}

void ChartOverlay::paintTitles(QPainter* painter, const QString (&titles)[2], bool rightAxis,
                               double width, double height, const QFont& font, const QColor& text) {
    painter->save();
    painter->setFont(font);
    painter->setPen(text);
    painter->drawText(QRectF(6, 0, width, height), Qt::AlignLeft | Qt::AlignVCenter, titles[0]);
    if (!titles[1].isEmpty() && rightAxis)
        painter->drawText(QRectF(0, 0, width - 6, height), Qt::AlignRight | Qt::AlignVCenter,
                          titles[1]);
    painter->restore();
}

void ChartOverlay::paintPlaceholder(QPainter* painter, const QRectF& plot, const QPalette& palette,
                                    bool computing) {
    painter->save();
    painter->setPen(palette.color(QPalette::PlaceholderText));
    painter->drawText(plot, Qt::AlignCenter | Qt::TextWordWrap,
                      computing ? tr("Computing…")
                                : tr("No profile: the plan has errors (see the plan check)."));
    painter->restore();
}

void ChartOverlay::paint(QPainter* painter, const QRectF& plot, const QPalette& pal,
                         const TimeWindow& window, const TaskWindows& tasks,
                         const QList<int>& highlighted, const std::vector<Line>& readout,
                         const QFont& labelFont) {
    const double view0 = window.start();
    const double view1 = window.end();
    auto xAt = [&](double t) { return window.xAt(t, plot.left(), plot.width()); };
    painter->save();
    painter->setClipRect(plot.adjusted(0, 0, 1, 1));
    painter->setRenderHint(QPainter::Antialiasing, false);

    // Task windows of the selected tasks: every copy and cycle in view, at least 1 px wide.
    const QColor shade = shadeColour(pal);
    for (int task : highlighted) {
        if (task < 0 || task >= static_cast<int>(tasks.taskCount()))
            continue;
        const auto& w = tasks.windows(task);
        auto it = std::lower_bound(w.begin(), w.end(),
                                   std::make_pair(view0, -std::numeric_limits<double>::infinity()));
        if (it != w.begin())
            --it;
        double lastRight = -std::numeric_limits<double>::infinity();
        for (; it != w.end() && it->first <= view1; ++it) {
            const double x0 = std::max(plot.left(), xAt(it->first));
            const double x1 = std::max(x0 + 1, std::min(plot.right(), xAt(it->second)));
            if (x1 <= lastRight)
                continue; // many copies within one pixel column
            painter->fillRect(QRectF(std::max(x0, lastRight), plot.top(),
                                     x1 - std::max(x0, lastRight), plot.height()),
                              shade);
            lastRight = x1;
        }
    }

    const QColor text = pal.color(QPalette::WindowText);
    auto vline = [&](double t, Qt::PenStyle style, double width) {
        const double x = xAt(t);
        if (x < plot.left() - 1 || x > plot.right() + 1)
            return;
        QPen pen(text, width, style);
        painter->setPen(pen);
        painter->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    };
    const double cursor = window.cursor();
    if (const auto second = window.second()) {
        QColor band = text;
        band.setAlpha(22);
        const double xa = std::clamp(xAt(std::min(cursor, *second)), plot.left(), plot.right());
        const double xb = std::clamp(xAt(std::max(cursor, *second)), plot.left(), plot.right());
        painter->fillRect(QRectF(xa, plot.top(), xb - xa, plot.height()), band);
        vline(*second, Qt::DashLine, 1.2);
    }
    vline(cursor, Qt::SolidLine, 1.2);

    if (const auto hover = window.hover()) {
        vline(*hover, Qt::DotLine, 1.0);
        // The readout in as many columns as the plot height needs.
        if (!readout.empty()) {
            painter->setFont(labelFont);
            const QFontMetricsF fm(labelFont);
            const double lineH = fm.height();
            const int count = static_cast<int>(readout.size());
            const int perColumn = std::max(1, static_cast<int>((plot.height() - 6) / lineH));
            const int columns = (count + perColumn - 1) / perColumn;
            const int rows = std::min(perColumn, count);
            double colW = 0;
            for (const Line& l : readout)
                colW = std::max(colW, fm.horizontalAdvance(l.text));
            colW += 17 + 8;
            const double w = colW * columns + 2;
            const double h = lineH * rows + 5;
            const double x = xAt(*hover);
            double bx = x + 10;
            if (bx + w > plot.right())
                bx = x - 10 - w;
            bx = std::max(bx, plot.left() + 2);
            const double by = plot.top() + 2;
            painter->setClipping(false);
            QColor bg = pal.color(QPalette::Base);
            bg.setAlpha(228);
            painter->setPen(QPen(pal.color(QPalette::Mid), 1));
            painter->setBrush(bg);
            painter->drawRect(QRectF(bx, by, w, h));
            for (int i = 0; i < count; ++i) {
                const double cx = bx + 1 + colW * (i / perColumn);
                const double ly = by + 2.5 + lineH * (i % perColumn);
                const QColor c = readout[static_cast<std::size_t>(i)].colour;
                if (c.isValid())
                    painter->fillRect(QRectF(cx + 4, ly + lineH / 2 - 1.5, 9, 3), c);
                painter->setPen(text);
                painter->drawText(QRectF(cx + (c.isValid() ? 17 : 4), ly, colW, lineH),
                                  Qt::AlignLeft | Qt::AlignVCenter,
                                  readout[static_cast<std::size_t>(i)].text);
            }
        }
    }
    painter->restore();
}

void ChartOverlay::paintBand(QPainter* painter, const QRectF& plot, const TimeWindow& window,
                             std::pair<double, double> range, const Band& band,
                             const QColor& colour, const QFont& font) {
    const double t0 = window.start(), t1 = window.end();
    const auto [y0, y1] = range;
    if (!(t1 > t0) || !(y1 > y0) || band.start.empty())
        return;
    auto x = [&](double t) { return plot.left() + (t - t0) / (t1 - t0) * plot.width(); };
    auto y = [&](double v) { return plot.bottom() - (v - y0) / (y1 - y0) * plot.height(); };
    const std::size_t n =
        std::min({band.start.size(), band.p5.size(), band.p50.size(), band.p95.size()});
    QPainterPath area, median;
    for (std::size_t j = 0; j < n; ++j) {
        const QPointF a(x(band.start[j]), y(band.p95[j]));
        const QPointF b(x(band.start[j] + band.window_s), y(band.p95[j]));
        j == 0 ? area.moveTo(a) : area.lineTo(a);
        area.lineTo(b);
        const QPointF m0(x(band.start[j]), y(band.p50[j]));
        j == 0 ? median.moveTo(m0) : median.lineTo(m0);
        median.lineTo(x(band.start[j] + band.window_s), y(band.p50[j]));
    }
    for (std::size_t j = n; j-- > 0;) {
        area.lineTo(x(band.start[j] + band.window_s), y(band.p5[j]));
        area.lineTo(x(band.start[j]), y(band.p5[j]));
    }
    area.closeSubpath();
    painter->save();
    painter->setClipRect(plot.adjusted(0, 0, 1, 1));
    painter->setRenderHint(QPainter::Antialiasing, true);
    QColor fill = colour;
    fill.setAlpha(60);
    painter->fillPath(area, fill);
    painter->setPen(QPen(colour, 1.6));
    painter->drawPath(median);
    painter->setFont(font);
    painter->setPen(colour.darker(120));
    painter->drawText(plot.adjusted(6, 4, -6, -4), Qt::AlignRight | Qt::AlignTop, band.label);
    painter->restore();
}

} // namespace lpg::ui
