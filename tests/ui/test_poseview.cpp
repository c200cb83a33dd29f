// The pose view: the drawn tool point is the model's tip at the cursor time, mapped through
// the view's transform; the scale stays put over the plan; playback advances in real time.

#include "plandocument.h"
#include "poseview.h"
#include "uitestsupport.h"

#include "io/library.h"
#include "machines/machine.h"

#include <QFileInfo>
#include <QImage>
#include <QSignalSpy>
#include <QtTest>

#include <cmath>

using namespace lpg;
using namespace lpg::ui;

namespace {

//! The machine state at sample k, read from the profile by the test itself: every DOF's
//! Position column (SI) and the payload.
std::vector<double> stateAt(const PlanDocument& doc, std::size_t k, double& payload) {
    const Profile& p = doc.computation()->profile;
    std::vector<double> q;
    for (const DofInfo& d : doc.machine()->dofs()) {
        const int c = p.find(d.value_name);
        q.push_back(c >= 0 ? p.columns[static_cast<std::size_t>(c)][static_cast<Eigen::Index>(k)]
                           : 0.0);
    }
    payload = p.column("payload_kg")[static_cast<Eigen::Index>(k)];
    return q;
}

} // namespace

class TestPoseView : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void tipIsTheModelsTip_data();
    void tipIsTheModelsTip();
    void scaleStaysWhileThePoseChanges();
    void playback();
    void noProfile();
};

void TestPoseView::initTestCase() {
    test::isolateSettings();
}

void TestPoseView::tipIsTheModelsTip_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<QSize>("size");
    // Every bundled example (machine types added later come with theirs), wide and tall.
    for (const std::string& path : io::examplePlanPaths()) {
        const QString id =
            QFileInfo(QString::fromStdString(path)).fileName().section(QLatin1Char('.'), 0, 0);
        QTest::newRow(qPrintable(id + QStringLiteral(", wide"))) << id << QSize(640, 420);
        QTest::newRow(qPrintable(id + QStringLiteral(", tall"))) << id << QSize(320, 520);
    }
}

void TestPoseView::tipIsTheModelsTip() {
    QFETCH(QString, example);
    QFETCH(QSize, size);
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, example.toLatin1().constData()));
    PoseView view(&doc);
    view.resize(size);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const Profile& p = doc.computation()->profile;
    const double end = static_cast<double>(p.size - 1) * p.dt;
    QList<QPointF> tips;
    // Fractions of the plan, and the middle of every task (a short hitch lift in a long pass
    // falls between the fractions).
    std::vector<double> times;
    for (double f : {0.0, 0.13, 0.3, 0.47, 0.62, 0.8, 1.0})
        times.push_back(f * end);
    for (const TaskInstance& i : doc.computation()->schedule.instances)
        times.push_back(std::min(end, 0.5 * (i.start_s + i.end_s)));
    for (const double t : times) {
        view.setTime(t);
        const QImage image = view.canvas()->grab().toImage(); // paints
        const std::size_t k = static_cast<std::size_t>(std::llround(t / p.dt));
        QCOMPARE(view.sampleTime(), static_cast<double>(k) * p.dt);
        double payload = 0;
        const PoseDrawing expected = doc.machine()->poseDrawing(stateAt(doc, k, payload), payload);
        // The view draws the model's drawing of that sample …
        QCOMPARE(view.drawing().tip.x, expected.tip.x);
        QCOMPARE(view.drawing().tip.y, expected.tip.y);
        // … and the tool point lands where the transform puts the model's tip.
        const QPointF mapped = view.sideTransform().map(QPointF(expected.tip.x, expected.tip.y));
        QVERIFY2(std::hypot(mapped.x() - view.drawnTip().x(), mapped.y() - view.drawnTip().y()) <
                     0.01,
                 qPrintable(QStringLiteral("t = %1").arg(t)));
        QVERIFY(view.canvas()->rect().contains(view.drawnTip().toPoint()));
        // The tip marker is really there: the highlight colour at the drawn position.
        const qreal dpr = image.devicePixelRatio();
        const QColor at = image.pixelColor((view.drawnTip() * dpr).toPoint() + QPoint(3, 0));
        const QColor highlight = view.palette().color(QPalette::Highlight);
        QVERIFY2(std::abs(at.hue() - highlight.hue()) < 25 || at == highlight,
                 qPrintable(at.name()));
        // Up is up: a larger model y is higher on screen.
        const QPointF above = view.sideTransform().map(QPointF(expected.tip.x, expected.tip.y + 1));
        QVERIFY(above.y() < mapped.y());
        if (!tips.contains(view.drawnTip()))
            tips << view.drawnTip();
    }
    QVERIFY(tips.size() >= 3); // the machine moves during the cycle
    QVERIFY(!view.stateText().isEmpty());
    // One line per joint and the payload, each value with its unit (° for a rotation).
    const QStringList state = view.stateText();
    QCOMPARE(state.size(), static_cast<qsizetype>(doc.machine()->dofs().size()) + 1);
    for (std::size_t i = 0; i < doc.machine()->dofs().size(); ++i) {
        const DofInfo& d = doc.machine()->dofs()[i];
        const QString unit = d.kind == DofKind::Angle    ? QStringLiteral("°")
                             : d.kind == DofKind::Length ? QStringLiteral(" m")
                                                         : QStringLiteral(" rpm");
        QVERIFY2(state[static_cast<qsizetype>(i)].contains(unit),
                 qPrintable(state[static_cast<qsizetype>(i)]));
    }
    QVERIFY(state.back().endsWith(QStringLiteral(" kg")) ||
            state.back().endsWith(QStringLiteral(" t")));
}

void TestPoseView::scaleStaysWhileThePoseChanges() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    PoseView view(&doc);
    view.resize(500, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setTime(1);
    const QTransform a = view.sideTransform();
    view.setTime(17);
    QCOMPARE(view.sideTransform(), a);
    // Aspect ratio kept: the same scale in x and y.
    QCOMPARE(std::abs(a.m11()), std::abs(a.m22()));
    // A slewing machine has a top view.
    QVERIFY(view.drawing().has_top);
    QVERIFY(!view.topTransform().isIdentity());
}

void TestPoseView::playback() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    PoseView view(&doc);
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setTime(2);
    view.setSpeed(5);
    QSignalSpy times(&view, &PoseView::timeChanged);
    view.playAction()->trigger();
    QVERIFY(view.isPlaying());
    QTest::qWait(400);
    view.playAction()->trigger();
    QVERIFY(!view.isPlaying());
    QVERIFY(times.count() >= 3);
    // 5 × real time: about 2 s of plan time in 0.4 s (generous for a busy machine).
    QVERIFY2(view.time() > 2.8 && view.time() < 6.5, qPrintable(QString::number(view.time())));
    // It loops over the play range.
    view.setPlayRange(10, 10.5);
    view.setTime(10.4);
    view.play();
    QTest::qWait(300);
    view.pause();
    QVERIFY(view.time() >= 10 && view.time() <= 10.5);
}

void TestPoseView::noProfile() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    Task t = doc.task(0);
    t.ramp = 0.9; // an error: nothing computed
    doc.setTask(0, t);
    QVERIFY(doc.waitForComputation());
    PoseView view(&doc);
    view.resize(300, 200);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(!view.canvas()->grab().isNull());
    QVERIFY(!view.playAction()->isEnabled());
}

QTEST_MAIN(TestPoseView)
#include "test_poseview.moc"
