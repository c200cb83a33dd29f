// Tasks as TSV (spreadsheets) and JSON (task objects): round trips, spreadsheet variants, errors.

#include "taskclipboard.h"
#include "uitestsupport.h"

#include "io/library.h"
#include "plan/planjson.h"

#include <QMimeData>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

namespace {
std::vector<Task> exampleTasks(const char* id) {
    const io::LoadedPlan l = io::loadPlanFile(io::examplePlanPath(id), *test::presets());
    return l.plan.tasks;
}

std::shared_ptr<const Machine> handler() {
    return test::presets()->find("material_handler_35t");
}

std::string jsonOf(const std::vector<Task>& tasks) {
    return tasksToJsonText(tasks).toStdString();
}
} // namespace

class TestTaskClipboard : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void tsvRoundTrip();
    void jsonRoundTrip();
    void mimeDataCarriesBoth();
    void spreadsheetVariants();
    void tsvErrors_data();
    void tsvErrors();
    void jsonErrors();
};

void TestTaskClipboard::initTestCase() {
    test::isolateSettings();
}

void TestTaskClipboard::tsvRoundTrip() {
    const std::vector<Task> tasks = exampleTasks("material_handler_listing2");
    QVERIFY(!tasks.empty());
    const QString tsv = tasksToTsv(tasks);
    QCOMPARE(tsv.count(QLatin1Char('\n')), static_cast<qsizetype>(tasks.size()));
    QVERIFY(!tsv.contains(QStringLiteral("time_ini"))); // header-less
    ParsedTasks back = tasksFromTsv(tsv, handler().get());
    QVERIFY2(back.ok(), qPrintable(back.errors.join(QLatin1Char('\n'))));
    QCOMPARE(back.tasks.size(), tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        const Task& a = tasks[i];
        const Task& b = back.tasks[i];
        QCOMPARE(b.name, a.name);
        QCOMPARE(b.start, a.start);
        QCOMPARE(b.time_ini_s, a.time_ini_s);
        QCOMPARE(b.duration_s, a.duration_s);
        QCOMPARE(b.value_ini, a.value_ini);
        QCOMPARE(b.value_fin, a.value_fin);
        QCOMPARE(b.velocity_max, a.velocity_max);
        QCOMPARE(b.ramp, a.ramp);
        QCOMPARE(b.load_kg, a.load_kg);
        QCOMPARE(b.repeats, a.repeats);
    }
    // Numbers in the C locale, shortest form, whatever the user's locale.
    const QLocale previous;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    Task t;
    t.name = "rotate";
    t.duration_s = 5.05;
    t.velocity_max = 7.5;
    t.load_kg = 2000;
    QCOMPARE(tasksToTsv({t}), QStringLiteral("rotate\tappend\t5.05\t\t\t7.5\t\t2000\t1\n"));
    QLocale::setDefault(previous);
}

void TestTaskClipboard::jsonRoundTrip() {
    for (const char* id :
         {"material_handler_listing2", "forest_forwarder_listing3", "material_handler_cycle"}) {
        const std::vector<Task> tasks = exampleTasks(id);
        const QString text = tasksToJsonText(tasks);
        QVERIFY(text.trimmed().startsWith(QLatin1Char('[')));
        ParsedTasks back = tasksFromJsonText(text);
        QVERIFY2(back.ok(), qPrintable(back.errors.join(QLatin1Char('\n'))));
        QCOMPARE(jsonOf(back.tasks), jsonOf(tasks)); // context keys and extras included
    }
    // A single task object, and a whole plan.
    QVERIFY(
        tasksFromJsonText(QStringLiteral(R"({"task": "wait", "params": {"duration": 2}})")).ok());
    const QString plan = QString::fromStdString(io::planText(
        io::loadPlanFile(io::examplePlanPath("material_handler_cycle"), *test::presets()).plan));
    QCOMPARE(tasksFromJsonText(plan).tasks.size(), std::size_t(9));
}

void TestTaskClipboard::mimeDataCarriesBoth() {
    const std::vector<Task> tasks = exampleTasks("material_handler_cycle");
    std::unique_ptr<QMimeData> data(tasksToMimeData({tasks[0], tasks[3]}));
    QVERIFY(data->hasText());
    QVERIFY(data->hasFormat(QString::fromLatin1(kTasksMimeType)));
    QCOMPARE(data->text(), tasksToTsv({tasks[0], tasks[3]}));
    const ParsedTasks back = tasksFromMimeData(data.get(), handler().get());
    QVERIFY(back.ok());
    QCOMPARE(jsonOf(back.tasks), jsonOf({tasks[0], tasks[3]}));
    // Text only (from a spreadsheet or an editor): JSON text is recognised too.
    QMimeData text;
    text.setText(tasksToJsonText({tasks[1]}));
    QCOMPARE(jsonOf(tasksFromMimeData(&text, handler().get()).tasks), jsonOf({tasks[1]}));
}

void TestTaskClipboard::spreadsheetVariants() {
    const QString text = QStringLiteral("task\ttime_ini\tduration\n"           // a header row
                                        "Rotate\t12,5\t5\t0\t50\t18\t0.45\r\n" // label, comma
                                        "\n"
                                        "arm_lift_mh\tsimultaneous\t3\n"
                                        "wait\t\t2\t\t\t\t\t\t4\n");
    ParsedTasks p = tasksFromTsv(text, handler().get());
    QVERIFY2(p.ok(), qPrintable(p.errors.join(QLatin1Char('\n'))));
    QCOMPARE(p.tasks.size(), std::size_t(3));
    QCOMPARE(p.tasks[0].name, std::string("rotate"));
    QCOMPARE(p.tasks[0].start, StartMode::Absolute);
    QCOMPARE(p.tasks[0].time_ini_s, 12.5);
    QCOMPARE(*p.tasks[0].ramp, 0.45);
    QVERIFY(!p.tasks[0].load_kg);
    QCOMPARE(p.tasks[1].name, std::string("arm_lift_mh"));
    QCOMPARE(p.tasks[1].start, StartMode::Simultaneous);
    QCOMPARE(p.tasks[2].repeats, 4);
    QVERIFY(!p.tasks[2].value_ini);
}

void TestTaskClipboard::tsvErrors_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown task") << QStringLiteral("dig\tappend\t3")
                                  << QStringLiteral("line 1: \"dig\" is not a task");
    QTest::newRow("bad number") << QStringLiteral("wait\tappend\t2\nrotate\tappend\tfive")
                                << QStringLiteral(
                                       "line 2, column 3 (duration): \"five\" is not a number");
    QTest::newRow("bad start") << QStringLiteral("wait\tsoon\t2")
                               << QStringLiteral("column 2 (time_ini)");
    QTest::newRow("too many") << QStringLiteral("wait\tappend\t2\t1\t2\t3\t4\t5\t6\t7")
                              << QStringLiteral("10 columns");
    QTest::newRow("repeats") << QStringLiteral("wait\tappend\t2\t\t\t\t\t\t1.5")
                             << QStringLiteral("task_repeats");
    QTest::newRow("empty") << QStringLiteral("\n\n") << QStringLiteral("no task rows");
}

void TestTaskClipboard::tsvErrors() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    const ParsedTasks p = tasksFromTsv(text, handler().get());
    QVERIFY(!p.ok());
    QVERIFY2(p.errors.join(QLatin1Char('\n')).contains(message),
             qPrintable(p.errors.join(QLatin1Char('\n'))));
}

void TestTaskClipboard::jsonErrors() {
    ParsedTasks p =
        tasksFromJsonText(QStringLiteral("[{\"task\": \"wait\", \"params\": {\"duration\": 2}},"));
    QVERIFY(!p.ok());
    QVERIFY(p.errors.front().contains(QStringLiteral("line 1")));
    p = tasksFromJsonText(QStringLiteral(R"([{"task": "wait", "prams": {}}])"));
    QVERIFY(!p.ok());
    QVERIFY(p.errors.join(QLatin1Char(' ')).contains(QStringLiteral("prams")));
    QVERIFY(!tasksFromJsonText(QStringLiteral("[]")).ok());
    QVERIFY(!tasksFromJsonText(QStringLiteral("42")).ok());
}

QTEST_MAIN(TestTaskClipboard)
#include "test_taskclipboard.moc"
