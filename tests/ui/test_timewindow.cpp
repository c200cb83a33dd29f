// The charts' shared time window and cursors (ui/charts/timewindow.h), without widgets: a plan
// of 41 samples 0.25 s apart (0 … 10 s); every expected window, time and sample below is
// worked out by hand from the rules in the header (minimum span 4 samples, windows moved
// inside the plan, zoom keeps the zoom point in place, cursors at their nearest sample).

#include "charts/timewindow.h"

#include <QtTest>

#include <optional>
#include <utility>

using namespace lpg::ui;

namespace {

//! The window is [t0, t1] (each within the usual floating-point tolerance of QCOMPARE).
#define COMPARE_WINDOW(w, t0, t1)                                                                  \
    do {                                                                                           \
        QCOMPARE((w).start(), double(t0));                                                         \
        QCOMPARE((w).end(), double(t1));                                                           \
    } while (false)

//! A window on the 10 s plan showing [t0, t1].
TimeWindow window(double t0, double t1) {
    TimeWindow w;
    w.setPlan(0.25, 41);
    w.setRange(t0, t1);
    return w;
}

} // namespace

class TestTimeWindow : public QObject {
    Q_OBJECT

private slots:
    void withoutAPlan();
    void thePlan();
    void setRange_data();
    void setRange();
    void unchangedRange();
    void zoom_data();
    void zoom();
    void wheelFactor();
    void pan_data();
    void pan();
    void pixels();
    void cursorSnapsToSamples();
    void secondCursorAndDeltaT();
    void revealAndStep();
    void newComputationKeepsTheZoom();
    void noProfileKeepsTheWindow();
};

void TestTimeWindow::withoutAPlan() {
    TimeWindow w;
    QVERIFY(!w.hasPlan());
    QCOMPARE(w.planEnd(), 0.0);
    COMPARE_WINDOW(w, 0, 1);
    QVERIFY(!w.setRange(0.2, 0.4)); // nothing to zoom
    COMPARE_WINDOW(w, 0, 1);
    QVERIFY(!w.setCursor(0.5)); // clamped to the empty plan: stays at 0
    QCOMPARE(w.cursor(), 0.0);
    QCOMPARE(w.sampleAt(3), std::size_t(0));
    QVERIFY(w.horizontalOnly()); // the default of the toolbar button
    QVERIFY(!w.second());
    QVERIFY(!w.deltaT());
}

void TestTimeWindow::thePlan() {
    TimeWindow w;
    w.setPlan(0.25, 41);
    QVERIFY(w.hasPlan());
    QCOMPARE(w.planEnd(), 10.0);
    COMPARE_WINDOW(w, 0, 10);
    QVERIFY(!w.isZoomed());
}

void TestTimeWindow::setRange_data() {
    QTest::addColumn<double>("t0");
    QTest::addColumn<double>("t1");
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("end");
    QTest::addColumn<bool>("zoomed");
    QTest::newRow("inside") << 2.0 << 6.0 << 2.0 << 6.0 << true;
    QTest::newRow("reversed") << 6.0 << 2.0 << 2.0 << 6.0 << true;
    // Shorter than 4 samples (1 s): widened about its middle, 5.25 s.
    QTest::newRow("too short") << 5.0 << 5.5 << 4.75 << 5.75 << true;
    QTest::newRow("a point") << 3.0 << 3.0 << 2.5 << 3.5 << true;
    // Moved inside the plan, keeping the span.
    QTest::newRow("before the start") << -2.0 << 1.0 << 0.0 << 3.0 << true;
    QTest::newRow("after the end") << 8.0 << 12.0 << 6.0 << 10.0 << true;
    QTest::newRow("too short at the end") << 9.9 << 10.0 << 9.0 << 10.0 << true;
    // Longer than the plan: the whole plan, not zoomed.
    QTest::newRow("longer than the plan") << -5.0 << 20.0 << 0.0 << 10.0 << false;
}

void TestTimeWindow::setRange() {
    QFETCH(double, t0);
    QFETCH(double, t1);
    QFETCH(double, start);
    QFETCH(double, end);
    QFETCH(bool, zoomed);
    TimeWindow w;
    w.setPlan(0.25, 41);
    w.setRange(1, 2); // from another window, so every row is a change
    QVERIFY(w.setRange(t0, t1));
    COMPARE_WINDOW(w, start, end);
    QCOMPARE(w.span(), end - start);
    QCOMPARE(w.isZoomed(), zoomed);
}

void TestTimeWindow::unchangedRange() {
    TimeWindow w = window(2, 6);
    QVERIFY(!w.setRange(2, 6));
    QVERIFY(!w.setRange(6, 2));
    TimeWindow whole;
    whole.setPlan(0.25, 41);
    QVERIFY(!whole.setRange(0, 10));
    QVERIFY(!whole.zoom(5, 2)); // out beyond the plan: still the whole plan
    whole.reset();
    COMPARE_WINDOW(whole, 0, 10);
}

void TestTimeWindow::zoom_data() {
    QTest::addColumn<double>("t0");
    QTest::addColumn<double>("t1");
    QTest::addColumn<double>("at");
    QTest::addColumn<double>("factor");
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("end");
    // 3 s is a quarter into [2, 6]: it stays a quarter into the halved window.
    QTest::newRow("in about 3 s") << 2.0 << 6.0 << 3.0 << 0.5 << 2.5 << 4.5;
    QTest::newRow("out about 3 s") << 2.5 << 4.5 << 3.0 << 2.0 << 2.0 << 6.0;
    QTest::newRow("in about the start") << 2.0 << 6.0 << 2.0 << 0.5 << 2.0 << 4.0;
    // Out about 9 s from [8, 10]: [7, 11], moved inside to [6, 10].
    QTest::newRow("out at the end") << 8.0 << 10.0 << 9.0 << 2.0 << 6.0 << 10.0;
    // Out about 1 s from [0, 4]: [−1, 7] moved inside to [0, 8].
    QTest::newRow("out past the start") << 0.0 << 4.0 << 1.0 << 2.0 << 0.0 << 8.0;
}

void TestTimeWindow::zoom() {
    QFETCH(double, t0);
    QFETCH(double, t1);
    QFETCH(double, at);
    QFETCH(double, factor);
    QFETCH(double, start);
    QFETCH(double, end);
    TimeWindow w = window(t0, t1);
    QVERIFY(w.zoom(at, factor));
    COMPARE_WINDOW(w, start, end);
}

void TestTimeWindow::wheelFactor() {
    QCOMPARE(TimeWindow::wheelFactor(1), 0.8);
    QCOMPARE(TimeWindow::wheelFactor(2), 0.64);
    QCOMPARE(TimeWindow::wheelFactor(-1), 1.25);
    QCOMPARE(TimeWindow::wheelFactor(0), 1.0);
}

void TestTimeWindow::pan_data() {
    QTest::addColumn<double>("dx");
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("end");
    // [2, 6] on 400 px: 100 px is 1 s; dragging right shows earlier times.
    QTest::newRow("right 100 px") << 100.0 << 1.0 << 5.0;
    QTest::newRow("left 100 px") << -100.0 << 3.0 << 7.0;
    QTest::newRow("right, past the start") << 400.0 << 0.0 << 4.0;
    QTest::newRow("left, past the end") << -800.0 << 6.0 << 10.0;
}

void TestTimeWindow::pan() {
    QFETCH(double, dx);
    QFETCH(double, start);
    QFETCH(double, end);
    TimeWindow w = window(2, 6);
    QVERIFY(w.panPixels(dx, 400));
    COMPARE_WINDOW(w, start, end);
    QCOMPARE(w.span(), 4.0);
    QVERIFY(!w.panPixels(50, 0)); // no plot
}

void TestTimeWindow::pixels() {
    // [2, 6] on a plot from x = 50 to 450.
    const TimeWindow w = window(2, 6);
    QCOMPARE(w.timeAt(50, 50, 400), 2.0);
    QCOMPARE(w.timeAt(150, 50, 400), 3.0);
    QCOMPARE(w.timeAt(450, 50, 400), 6.0);
    QCOMPARE(w.timeAt(550, 50, 400), 7.0); // beyond the plot: beyond the window
    QCOMPARE(w.timeAt(300, 50, 0), 2.0);   // no plot: the start
    QCOMPARE(w.xAt(4, 50, 400), 250.0);
    QCOMPARE(w.xAt(2, 50, 400), 50.0);
    QCOMPARE(w.clampToWindow(7), 6.0);
    QCOMPARE(w.clampToWindow(1), 2.0);
    QCOMPARE(w.clampToWindow(3.3), 3.3);
}

void TestTimeWindow::cursorSnapsToSamples() {
    TimeWindow w;
    w.setPlan(0.25, 41);
    QVERIFY(w.setCursor(3.3));
    QVERIFY(!w.setCursor(3.3));
    QCOMPARE(w.cursor(), 3.3);                  // where it was put
    QCOMPARE(w.sampleAt(3.3), std::size_t(13)); // 13.2 samples
    QCOMPARE(w.sampleTimeAt(3.3), 3.25);        // read at its nearest sample
    QCOMPARE(w.sampleTimeAt(3.4), 3.5);         // 13.6 → 14
    QCOMPARE(w.sampleTimeAt(3.375), 3.5);       // 13.5: halfway rounds up
    QVERIFY(w.setCursor(-1));
    QCOMPARE(w.cursor(), 0.0);
    QVERIFY(w.setCursor(12));
    QCOMPARE(w.cursor(), 10.0);
    QCOMPARE(w.sampleAt(12), std::size_t(40));
}

void TestTimeWindow::secondCursorAndDeltaT() {
    TimeWindow w;
    w.setPlan(0.25, 41);
    w.setCursor(3.3); // sample 13, 3.25 s
    w.setSecond(1.1); // 4.4 → sample 4, 1 s
    QCOMPARE(*w.second(), 1.1);
    QCOMPARE(*w.deltaT(), 2.25);
    QCOMPARE(*w.cursorSamples(), std::make_pair(std::size_t(4), std::size_t(13)));
    w.setSecond(7.6); // 30.4 → sample 30, 7.5 s: the second cursor is the later one
    QCOMPARE(*w.deltaT(), 4.25);
    QCOMPARE(*w.cursorSamples(), std::make_pair(std::size_t(13), std::size_t(30)));
    w.setSecond(-3);
    QCOMPARE(*w.second(), 0.0);
    w.setSecond(std::nullopt);
    QVERIFY(!w.second());
    QVERIFY(!w.deltaT());
    QVERIFY(!w.cursorSamples());
}

void TestTimeWindow::revealAndStep() {
    TimeWindow w = window(2, 6);
    QVERIFY(!w.reveal(5)); // in view
    QVERIFY(!w.reveal(6));
    QVERIFY(w.reveal(8)); // centred on 8 s: [6, 10]
    COMPARE_WINDOW(w, 6, 10);
    QVERIFY(w.reveal(0.5)); // centred on 0.5 s, moved inside: [0, 4]
    COMPARE_WINDOW(w, 0, 4);
    w.setCursor(3);
    QCOMPARE(w.steppedCursor(1, false), 3.25); // one sample
    QCOMPARE(w.steppedCursor(-1, false), 2.75);
    QCOMPARE(w.steppedCursor(1, true), 3.08); // 1/50 of the 4 s window
    QCOMPARE(w.steppedCursor(-1, true), 2.92);
}

void TestTimeWindow::newComputationKeepsTheZoom() {
    // A zoomed window that still starts in the shorter plan is cut at its end.
    TimeWindow w = window(2, 6);
    w.setCursor(8);
    w.setSecond(9);
    w.setPlan(0.25, 21); // 0 … 5 s
    QCOMPARE(w.planEnd(), 5.0);
    COMPARE_WINDOW(w, 2, 5);
    QVERIFY(w.isZoomed());
    QCOMPARE(w.cursor(), 5.0);
    QCOMPARE(*w.second(), 5.0);
    // One that starts after the new end shows the whole plan.
    TimeWindow late = window(6, 10);
    late.setPlan(0.25, 21);
    COMPARE_WINDOW(late, 0, 5);
    QVERIFY(!late.isZoomed());
    // Not zoomed: the whole of the longer plan.
    TimeWindow whole;
    whole.setPlan(0.25, 21);
    whole.setPlan(0.25, 41);
    COMPARE_WINDOW(whole, 0, 10);
}

void TestTimeWindow::noProfileKeepsTheWindow() {
    TimeWindow w = window(2, 6);
    w.setCursor(4);
    w.clearPlan();
    QVERIFY(!w.hasPlan());
    COMPARE_WINDOW(w, 2, 6); // for when the plan computes again
    QVERIFY(!w.setRange(3, 5));
    QCOMPARE(w.cursor(), 4.0);
    w.setPlan(0.25, 41);
    COMPARE_WINDOW(w, 2, 6);
    QCOMPARE(w.cursor(), 4.0);
}

QTEST_GUILESS_MAIN(TestTimeWindow)
#include "test_timewindow.moc"
