#pragma once

// The hourly load curve of a fleet (fleet.md §3): one panel per energy carrier [MW], stacked by
// category, on one time axis over the year in local time. Zoom with the wheel or +/−, pan by
// dragging or with the arrow keys, Home (or a double-click) shows the whole year; the cursor
// follows the mouse and reads out the hour, the total and every category. Each pixel column
// shows the hour with the largest total in it, so no peak is lost when the year is squeezed.

#include "fleet/fleet.h"

#include <QColor>
#include <QList>
#include <QString>
#include <QWidget>

namespace lpg::ui {

class FleetLoadChart : public QWidget {
    Q_OBJECT

public:
    explicit FleetLoadChart(QWidget* parent = nullptr);

    //! Shows `result` on `calendar` (copied).
    void setResult(const fleet::FleetResult& result, const fleet::Calendar& calendar);
    void clear();

    //! The visible window [first, last) in hours of the year.
    double windowStart() const { return t0_; }
    double windowEnd() const { return t1_; }
    void setWindow(double first, double last);
    void resetZoom();
    //! The hour under the cursor, or −1.
    int cursorHour() const { return cursor_; }
    void setCursorHour(int hour);
    //! The readout of the cursor for a carrier: "2030-04-01T07:00:00+02:00: 1781 MW (…)".
    QString readout(fleet::Carrier carrier) const;
    QColor categoryColour(int category) const;

    QSize sizeHint() const override { return {760, 480}; }
    QSize minimumSizeHint() const override { return {240, 200}; }

signals:
    void windowChanged(double first, double last);
    void cursorChanged(int hour);

protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    QRectF plotArea() const;
    double hourAt(double x) const;
    double xOf(double hour) const;
    void zoom(double factor, double aroundHour);

    fleet::Calendar calendar_;
    QList<QString> categories_;
    //! [carrier][category] → kWh per hour.
    std::array<std::vector<std::vector<double>>, fleet::kCarrierCount> series_;
    std::array<std::vector<double>, fleet::kCarrierCount> totals_;
    double t0_ = 0, t1_ = 1;
    int cursor_ = -1;
    bool dragging_ = false;
    double dragX_ = 0, dragT0_ = 0;
};

} // namespace lpg::ui
