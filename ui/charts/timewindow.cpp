#include "timewindow.h"

#include "profile/profilequery.h"

#include <algorithm>
#include <cmath>

namespace lpg::ui {

void TimeWindow::setPlan(double dt, std::size_t samples) {
    dt_ = dt;
    samples_ = samples;
    end_ = gridEnd(dt, samples);
    if (!zoomed_ || t0_ >= end_) {
        t0_ = 0;
        t1_ = end_ > 0 ? end_ : 1;
        zoomed_ = false;
    } else {
        t1_ = std::min(t1_, end_);
    }
    cursor_ = std::clamp(cursor_, 0.0, std::max(end_, 0.0));
    if (second_)
        second_ = std::clamp(*second_, 0.0, std::max(end_, 0.0));
}

void TimeWindow::clearPlan() {
    samples_ = 0;
    end_ = 0;
}

bool TimeWindow::setRange(double t0, double t1) {
    if (end_ <= 0)
        return false;
    if (t1 < t0)
        std::swap(t0, t1);
    const double minSpan = std::min(end_, std::max(4 * dt_, 1e-3));
    if (t1 - t0 < minSpan) {
        const double mid = 0.5 * (t0 + t1);
        t0 = mid - 0.5 * minSpan;
        t1 = mid + 0.5 * minSpan;
    }
    const double span = std::min(t1 - t0, end_);
    if (t0 < 0) {
        t0 = 0;
        t1 = span;
    }
    if (t1 > end_) {
        t1 = end_;
        t0 = end_ - span;
    }
    if (t0 == t0_ && t1 == t1_)
        return false;
    t0_ = t0;
    t1_ = t1;
    zoomed_ = t0 > 0 || t1 < end_;
    return true;
}

void TimeWindow::reset() {
    t0_ = 0;
    t1_ = end_ > 0 ? end_ : 1;
    zoomed_ = false;
}

bool TimeWindow::zoom(double t, double factor) {
    const double span = t1_ - t0_;
    const double t0 = t - (t - t0_) * factor;
    return setRange(t0, t0 + span * factor);
}

double TimeWindow::wheelFactor(double steps) {
    return std::pow(0.8, steps);
}

bool TimeWindow::panPixels(double dx, double width) {
    if (width <= 0)
        return false;
    const double shift = -dx / width * (t1_ - t0_);
    return setRange(t0_ + shift, t1_ + shift);
}

double TimeWindow::clampToWindow(double t) const {
    return std::clamp(t, t0_, t1_);
}

double TimeWindow::timeAt(double x, double left, double width) const {
    if (width <= 0)
        return t0_;
    return t0_ + (x - left) / width * (t1_ - t0_);
}

double TimeWindow::xAt(double t, double left, double width) const {
    return left + (t - t0_) / std::max(t1_ - t0_, 1e-12) * width;
}

bool TimeWindow::setCursor(double t) {
    t = std::clamp(t, 0.0, std::max(0.0, end_));
    if (t == cursor_)
        return false;
    cursor_ = t;
    return true;
}

bool TimeWindow::reveal(double t) {
    if (t >= t0_ && t <= t1_)
        return false;
    const double span = t1_ - t0_;
    return setRange(t - span / 2, t + span / 2);
}

double TimeWindow::steppedCursor(int direction, bool large) const {
    const double step = large ? (t1_ - t0_) / 50 : dt_;
    return cursor_ + direction * step;
}

void TimeWindow::setSecond(std::optional<double> t) {
    if (t)
        t = std::clamp(*t, 0.0, std::max(0.0, end_));
    second_ = t;
}

std::size_t TimeWindow::sampleAt(double t) const {
    return nearestSample(t, dt_, samples_);
}

double TimeWindow::sampleTimeAt(double t) const {
    return static_cast<double>(sampleAt(t)) * dt_;
}

std::optional<std::pair<std::size_t, std::size_t>> TimeWindow::cursorSamples() const {
    if (!second_)
        return std::nullopt;
    return std::make_pair(sampleAt(std::min(cursor_, *second_)),
                          sampleAt(std::max(cursor_, *second_)));
}

std::optional<double> TimeWindow::deltaT() const {
    if (!second_)
        return std::nullopt;
    return std::abs(sampleTimeAt(*second_) - sampleTimeAt(cursor_));
}

} // namespace lpg::ui
