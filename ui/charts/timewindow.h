#pragma once

// The time window every chart shares and the cursors, pure: the visible window [start, end]
// on a plan sampled on t_k = k·dt up to its end, zoom about a time, pan, reset, the cursor and
// the second cursor (clamped to the plan, read at their nearest samples), the time under the
// mouse, and whether a rubber band zooms only the time axis. No widgets: ChartPanel applies
// the window to its charts and emits the signals.

#include <cstddef>
#include <optional>
#include <utility>

namespace lpg::ui {

class TimeWindow {
public:
    // --- the plan ---------------------------------------------------------------------------
    //! A new computation with `samples` samples at `dt` [s]: a zoomed window that still starts
    //! in the plan is kept (cut at its end), otherwise the window shows the whole plan; the
    //! cursors are clamped into it.
    void setPlan(double dt, std::size_t samples);
    //! No profile (the plan has errors): window and cursors stay for when it computes again.
    void clearPlan();
    bool hasPlan() const { return samples_ > 0; }
    //! End of the plan [s] (the last sample; 0 without a plan).
    double planEnd() const { return end_; }
    double dt() const { return dt_; }
    std::size_t samples() const { return samples_; }

    // --- the window -------------------------------------------------------------------------
    double start() const { return t0_; } //!< [s]
    double end() const { return t1_; }   //!< [s]
    double span() const { return t1_ - t0_; }
    bool isZoomed() const { return zoomed_; }
    //! Shows [t0, t1]: swapped if reversed, widened about its middle to at least 4 samples
    //! (and 1 ms, at most the plan), moved inside the plan. False if nothing changed or there
    //! is no plan.
    bool setRange(double t0, double t1);
    //! The whole plan (0 … 1 s without one).
    void reset();
    //! Zooms by `factor` (< 1 = in) about time t: t stays where it is on the axis.
    bool zoom(double t, double factor);
    //! Zoom factor of `steps` wheel notches (one notch = 120 eighths of a degree): 0.8ⁿ.
    static double wheelFactor(double steps);
    //! Moves the window by `dx` pixels of a plot `width` pixels wide (dragging the plot right
    //! shows earlier times).
    bool panPixels(double dx, double width);
    //! t clamped into the window.
    double clampToWindow(double t) const;

    //! Time at x on a plot whose time axis spans `width` pixels from `left`.
    double timeAt(double x, double left, double width) const;
    //! x of time t on that plot.
    double xAt(double t, double left, double width) const;

    // --- cursors ----------------------------------------------------------------------------
    double cursor() const { return cursor_; }
    //! Moves the cursor (clamped to the plan); false if it did not move.
    bool setCursor(double t);
    //! The window after moving the cursor to t so that it shows the cursor: unchanged if it
    //! does, else the same span centred on it. Returns whether the window changed.
    bool reveal(double t);
    //! Where the arrow keys move the cursor: a sample, or with `large` 1/50 of the window,
    //! in `direction` (−1, +1).
    double steppedCursor(int direction, bool large) const;
    std::optional<double> second() const { return second_; }
    //! Sets or clears the second cursor (clamped to the plan).
    void setSecond(std::optional<double> t);

    //! The sample nearest to a time (0 without a plan) and its time.
    std::size_t sampleAt(double t) const;
    double sampleTimeAt(double t) const;
    //! The samples of the earlier and the later cursor; none without a second cursor.
    std::optional<std::pair<std::size_t, std::size_t>> cursorSamples() const;
    //! Δt between the samples of the two cursors [s] (≥ 0); none without a second cursor.
    std::optional<double> deltaT() const;

    //! The time under the mouse, while it is over a chart.
    std::optional<double> hover() const { return hover_; }
    void setHover(std::optional<double> t) { hover_ = t; }

    // --- rubber band ------------------------------------------------------------------------
    bool horizontalOnly() const { return horizontalOnly_; }
    void setHorizontalOnly(bool on) { horizontalOnly_ = on; }

private:
    double dt_ = 0.01;
    std::size_t samples_ = 0;
    double end_ = 0;
    double t0_ = 0;
    double t1_ = 1;
    bool zoomed_ = false;
    double cursor_ = 0;
    std::optional<double> second_;
    std::optional<double> hover_;
    bool horizontalOnly_ = true;
};

} // namespace lpg::ui
