#include "fleetloadchart.h"

#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {

constexpr double kMinSpan = 12; // hours

QString carrierTitle(fleet::Carrier c) {
    switch (c) {
    case fleet::Carrier::Diesel:
        return FleetLoadChart::tr("Diesel (LHV) [MW]");
    case fleet::Carrier::Hvo:
        return FleetLoadChart::tr("HVO (LHV) [MW]");
    case fleet::Carrier::Grid:
        return FleetLoadChart::tr("Grid electricity [MW]");
    case fleet::Carrier::H2:
        return FleetLoadChart::tr("Hydrogen (LHV) [MW]");
    }
    return {};
}

//! A step of 1, 2 or 5 × 10^n near `raw`.
double niceStep(double raw) {
    if (!(raw > 0))
        return 1;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

//! Local date and time of an hour ("2030-04-01T07:00:00+02:00" → parts).
struct Local {
    int month, day, hour;
};
Local localOf(const fleet::Hour& h) {
    const std::string iso = fleet::isoTime(h);
    return {std::stoi(iso.substr(5, 2)), std::stoi(iso.substr(8, 2)), std::stoi(iso.substr(11, 2))};
}

} // namespace

FleetLoadChart::FleetLoadChart(QWidget* parent)
    : QWidget(parent) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent, false);
    setToolTip(tr("Wheel or +/− to zoom, drag or arrow keys to pan, Home or double-click for the "
                  "whole year"));
}

void FleetLoadChart::clear() {
    calendar_ = {};
    categories_.clear();
    for (auto& s : series_)
        s.clear();
    for (auto& t : totals_)
        t.clear();
    cursor_ = -1;
    update();
}

void FleetLoadChart::setResult(const fleet::FleetResult& r, const fleet::Calendar& calendar) {
    const bool sameYear = calendar_.hours.size() == calendar.hours.size() && !categories_.isEmpty();
    calendar_ = calendar;
    categories_.clear();
    for (const std::string& c : r.categories)
        categories_ << QString::fromStdString(c);
    for (std::size_t k = 0; k < fleet::kCarrierCount; ++k) {
        series_[k].clear();
        for (const auto& cat : r.category_hourly)
            series_[k].push_back(cat[k]);
        totals_[k] = r.total_hourly[k];
    }
    if (!sameYear) {
        t0_ = 0;
        t1_ = std::max<double>(1, static_cast<double>(calendar_.hours.size()));
        cursor_ = -1;
    }
    update();
}

QColor FleetLoadChart::categoryColour(int category) const {
    static const QColor kColours[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e),
                                      QColor(0x2c, 0xa0, 0x2c), QColor(0x94, 0x67, 0xbd),
                                      QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2),
                                      QColor(0x7f, 0x7f, 0x7f), QColor(0xbc, 0xbd, 0x22),
                                      QColor(0x17, 0xbe, 0xcf), QColor(0xd6, 0x27, 0x28)};
    return kColours[static_cast<std::size_t>(category) % std::size(kColours)];
}

void FleetLoadChart::setWindow(double first, double last) {
    const double n = std::max<double>(1, static_cast<double>(calendar_.hours.size()));
    double span = std::clamp(last - first, std::min(kMinSpan, n), n);
    first = std::clamp(first, 0.0, n - span);
    if (first == t0_ && first + span == t1_)
        return;
    t0_ = first;
    t1_ = first + span;
    emit windowChanged(t0_, t1_);
    update();
}

void FleetLoadChart::resetZoom() {
    setWindow(0, static_cast<double>(calendar_.hours.size()));
}

void FleetLoadChart::setCursorHour(int hour) {
    if (hour >= static_cast<int>(calendar_.hours.size()))
        hour = -1;
    if (hour == cursor_)
        return;
    cursor_ = hour;
    emit cursorChanged(hour);
    update();
}

QString FleetLoadChart::readout(fleet::Carrier carrier) const {
    if (cursor_ < 0)
        return {};
    const std::size_t k = static_cast<std::size_t>(carrier);
    const std::size_t h = static_cast<std::size_t>(cursor_);
    QStringList parts;
    for (int c = 0; c < categories_.size(); ++c) {
        const double v = h < series_[k][static_cast<std::size_t>(c)].size()
                             ? series_[k][static_cast<std::size_t>(c)][h] * 1e-3
                             : 0.0;
        if (v != 0)
            parts << tr("%1 %2").arg(categories_[c], QLocale().toString(v, 'g', 4));
    }
    const double total = h < totals_[k].size() ? totals_[k][h] * 1e-3 : 0.0;
    QString s = tr("%1: %2 MW")
                    .arg(QString::fromStdString(fleet::isoTime(calendar_.hours[h])),
                         QLocale().toString(total, 'g', 5));
    if (!parts.isEmpty())
        s += QStringLiteral(" (") + parts.join(QStringLiteral(", ")) + QStringLiteral(")");
    return s;
}

QRectF FleetLoadChart::plotArea() const {
    const double left = 64, right = 12, top = 26, bottom = 30;
    return QRectF(left, top, std::max(10.0, width() - left - right),
                  std::max(10.0, height() - top - bottom));
}

double FleetLoadChart::hourAt(double x) const {
    const QRectF a = plotArea();
    return t0_ + (x - a.left()) / a.width() * (t1_ - t0_);
}

double FleetLoadChart::xOf(double hour) const {
    const QRectF a = plotArea();
    return a.left() + (hour - t0_) / (t1_ - t0_) * a.width();
}

void FleetLoadChart::zoom(double factor, double around) {
    const double first = around - (around - t0_) * factor;
    const double last = around + (t1_ - around) * factor;
    setWindow(first, last);
}

void FleetLoadChart::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    p.setPen(palette().text().color());
    if (calendar_.hours.empty()) {
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("No fleet scenario is open.\nFile → Open Scenario… reads a "
                      "*.lpg-fleet.json file."));
        return;
    }
    const QRectF area = plotArea();
    const QFontMetrics fm(font());
    // Legend.
    double lx = area.left();
    for (int c = 0; c < categories_.size(); ++c) {
        const QRectF box(lx, 6, 12, 12);
        p.fillRect(box, categoryColour(c));
        p.drawText(QPointF(lx + 16, 6 + fm.ascent()), categories_[c]);
        lx += 16 + fm.horizontalAdvance(categories_[c]) + 14;
    }
    const int panels = static_cast<int>(fleet::kCarrierCount);
    const double gap = 8;
    const double ph = (area.height() - gap * (panels - 1)) / panels;
    const int columns = std::max(1, static_cast<int>(area.width()));
    const std::size_t n = calendar_.hours.size();
    for (int k = 0; k < panels; ++k) {
        const QRectF panel(area.left(), area.top() + k * (ph + gap), area.width(), ph);
        p.setPen(palette().mid().color());
        p.drawRect(panel);
        const auto& total = totals_[static_cast<std::size_t>(k)];
        // The hour of each pixel column with the largest total.
        std::vector<std::size_t> pick(static_cast<std::size_t>(columns), n);
        double maxMW = 0;
        for (int x = 0; x < columns; ++x) {
            const double a = t0_ + (t1_ - t0_) * x / columns;
            const double b = t0_ + (t1_ - t0_) * (x + 1) / columns;
            std::size_t h0 = static_cast<std::size_t>(std::floor(a));
            std::size_t h1 = std::max(h0 + 1, static_cast<std::size_t>(std::ceil(b)));
            h1 = std::min(h1, n);
            std::size_t best = h0;
            for (std::size_t h = h0; h < h1; ++h)
                if (total[h] > total[best])
                    best = h;
            if (best < n) {
                pick[static_cast<std::size_t>(x)] = best;
                maxMW = std::max(maxMW, total[best] * 1e-3);
            }
        }
        const QString title = carrierTitle(static_cast<fleet::Carrier>(k));
        p.setPen(palette().text().color());
        p.drawText(panel.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop, title);
        if (maxMW <= 0) {
            p.setPen(palette().mid().color());
            p.drawText(panel, Qt::AlignCenter, tr("not used by this fleet in this window"));
            continue;
        }
        const double step = niceStep(maxMW / 3);
        const double top = std::ceil(maxMW / step) * step;
        const auto yOf = [&](double mw) { return panel.bottom() - mw / top * panel.height(); };
        // Y grid and labels.
        for (double v = 0; v <= top + step * 1e-9; v += step) {
            const double y = yOf(v);
            p.setPen(QPen(palette().midlight().color(), 0, Qt::DotLine));
            p.drawLine(QPointF(panel.left(), y), QPointF(panel.right(), y));
            p.setPen(palette().text().color());
            p.drawText(QRectF(0, y - fm.height() / 2.0, panel.left() - 6, fm.height()),
                       Qt::AlignRight | Qt::AlignVCenter, QLocale().toString(v, 'g', 4));
        }
        // Stacked columns.
        for (int x = 0; x < columns; ++x) {
            const std::size_t h = pick[static_cast<std::size_t>(x)];
            if (h >= n)
                continue;
            double below = 0;
            for (int c = 0; c < categories_.size(); ++c) {
                const double v =
                    series_[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)][h] * 1e-3;
                if (v <= 0)
                    continue;
                const double y0 = yOf(below), y1 = yOf(below + v);
                p.fillRect(QRectF(panel.left() + x, y1, 1.0, y0 - y1), categoryColour(c));
                below += v;
            }
        }
        p.setPen(palette().text().color());
        p.drawText(panel.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop, title);
    }
    // Time axis: months, days or hours, by the span.
    const double span = t1_ - t0_;
    p.setPen(palette().text().color());
    const double axisY = area.bottom() + fm.ascent() + 4;
    int lastLabelRight = -1000;
    const std::size_t h0 = static_cast<std::size_t>(std::max(0.0, std::floor(t0_)));
    const std::size_t h1 = std::min(n, static_cast<std::size_t>(std::ceil(t1_)));
    const int hourStep = span > 24 * 60   ? 0
                         : span > 24 * 10 ? 24 * 7
                         : span > 24 * 3  ? 24
                         : span > 36      ? 6
                                          : 1;
    for (std::size_t h = h0; h < h1; ++h) {
        const fleet::Hour& hr = calendar_.hours[h];
        if (hr.local_h != std::floor(hr.local_h))
            continue;
        const Local l = localOf(hr);
        QString label;
        if (hourStep == 0) {
            if (l.day != 1 || l.hour != 0)
                continue;
            label = QLocale().monthName(l.month, QLocale::ShortFormat);
        } else if (hourStep >= 24) {
            if (l.hour != 0 || (hourStep > 24 && hr.weekday != 1))
                continue;
            label = QStringLiteral("%1-%2")
                        .arg(l.month, 2, 10, QLatin1Char('0'))
                        .arg(l.day, 2, 10, QLatin1Char('0'));
        } else {
            if (l.hour % hourStep != 0)
                continue;
            label = l.hour == 0 ? QStringLiteral("%1-%2")
                                      .arg(l.month, 2, 10, QLatin1Char('0'))
                                      .arg(l.day, 2, 10, QLatin1Char('0'))
                                : QStringLiteral("%1:00").arg(l.hour, 2, 10, QLatin1Char('0'));
        }
        const double x = xOf(static_cast<double>(h));
        p.setPen(QPen(palette().midlight().color(), 0, Qt::DotLine));
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        const int w = fm.horizontalAdvance(label);
        if (x - w / 2.0 > lastLabelRight + 6) {
            p.setPen(palette().text().color());
            p.drawText(QPointF(x - w / 2.0, axisY), label);
            lastLabelRight = static_cast<int>(x + w / 2.0);
        }
    }
    p.drawText(
        QRectF(area.left(), axisY + 2, area.width(), fm.height()), Qt::AlignRight | Qt::AlignTop,
        tr("local time (%1), %2").arg(QString::fromStdString(calendar_.zone)).arg(calendar_.year));
    // Cursor and its readout.
    if (cursor_ >= 0) {
        const double x = xOf(cursor_ + 0.5);
        p.setPen(QPen(palette().highlight().color(), 1));
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        for (int k = 0; k < panels; ++k) {
            const QRectF panel(area.left(), area.top() + k * (ph + gap), area.width(), ph);
            const QString text =
                fm.elidedText(readout(static_cast<fleet::Carrier>(k)), Qt::ElideRight,
                              static_cast<int>(panel.width()) - 16);
            const QRectF box = fm.boundingRect(panel.adjusted(6, 0, -6, 0).toRect(),
                                               Qt::AlignRight | Qt::AlignTop, text);
            const QRectF padded = box.adjusted(-3, 1, 3, 3);
            p.fillRect(padded.translated(0, 2), palette().toolTipBase());
            p.setPen(palette().toolTipText().color());
            p.drawText(box.translated(0, 3), Qt::AlignRight | Qt::AlignTop, text);
        }
    }
}

void FleetLoadChart::wheelEvent(QWheelEvent* e) {
    if (calendar_.hours.empty())
        return;
    const double steps = e->angleDelta().y() / 120.0;
    zoom(std::pow(0.8, steps), hourAt(e->position().x()));
    e->accept();
}

void FleetLoadChart::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton) {
        dragging_ = true;
        dragX_ = e->position().x();
        dragT0_ = t0_;
        setCursor(Qt::ClosedHandCursor);
    }
}

void FleetLoadChart::mouseMoveEvent(QMouseEvent* e) {
    const QRectF a = plotArea();
    if (dragging_) {
        const double dh = (e->position().x() - dragX_) / a.width() * (t1_ - t0_);
        const double span = t1_ - t0_;
        setWindow(dragT0_ - dh, dragT0_ - dh + span);
    }
    if (a.contains(e->position()) && !calendar_.hours.empty())
        setCursorHour(static_cast<int>(std::floor(hourAt(e->position().x()))));
}

void FleetLoadChart::mouseReleaseEvent(QMouseEvent*) {
    dragging_ = false;
    unsetCursor();
}

void FleetLoadChart::mouseDoubleClickEvent(QMouseEvent*) {
    resetZoom();
}

void FleetLoadChart::keyPressEvent(QKeyEvent* e) {
    const double mid = (t0_ + t1_) / 2, span = t1_ - t0_;
    switch (e->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoom(0.5, cursor_ >= 0 ? cursor_ : mid);
        break;
    case Qt::Key_Minus:
        zoom(2.0, cursor_ >= 0 ? cursor_ : mid);
        break;
    case Qt::Key_Left:
        setWindow(t0_ - span / 4, t1_ - span / 4);
        break;
    case Qt::Key_Right:
        setWindow(t0_ + span / 4, t1_ + span / 4);
        break;
    case Qt::Key_Home:
        resetZoom();
        break;
    default:
        QWidget::keyPressEvent(e);
        return;
    }
    e->accept();
}

void FleetLoadChart::leaveEvent(QEvent*) {
    setCursorHour(-1);
}

} // namespace lpg::ui
