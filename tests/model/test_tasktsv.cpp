// The spreadsheet (TSV) form of tasks (model/plan/tasktsv) and the "time_ini" keywords: the
// text written for hand-made tasks, what a spreadsheet may send back, and the error lines.

#include "plan/tasktsv.h"

#include <QtTest>

using namespace lpg;

namespace {

QStringList errorsOf(const TsvTasks& t) {
    QStringList out;
    for (const std::string& e : t.errors)
        out << QString::fromStdString(e);
    return out;
}

} // namespace

class TestTaskTsv : public QObject {
    Q_OBJECT

private slots:
    void startKeywords();
    void writes();
    void reads();
    void numbers_data();
    void numbers();
    void taskNames();
    void errors_data();
    void errors();
};

void TestTaskTsv::startKeywords() {
    QCOMPARE(startKeyword(StartMode::Append), std::string_view("append"));
    QCOMPARE(startKeyword(StartMode::Simultaneous), std::string_view("simultan"));
    QVERIFY(startKeyword(StartMode::Absolute).empty());
    QCOMPARE(startModeOf("append"), std::optional<StartMode>(StartMode::Append));
    QCOMPARE(startModeOf("simultan"), std::optional<StartMode>(StartMode::Simultaneous));
    QCOMPARE(startModeOf("simultaneous"), std::optional<StartMode>(StartMode::Simultaneous));
    QVERIFY(!startModeOf("Append")); // keywords are case-sensitive, as in the plan file
    QVERIFY(!startModeOf("12"));
    QVERIFY(!startModeOf(""));
}

void TestTaskTsv::writes() {
    Task rotate;
    rotate.name = "rotate";
    rotate.start = StartMode::Absolute;
    rotate.time_ini_s = 12.5;
    rotate.duration_s = 5;
    rotate.value_ini = 0;
    rotate.value_fin = 50;
    rotate.velocity_max = 18;
    rotate.ramp = 0.45;
    rotate.repeats = 2;
    Task wait;
    wait.name = "wait";
    wait.duration_s = 2.5;
    wait.load_kg = 500;
    Task lift;
    lift.name = "boom_lift";
    lift.start = StartMode::Simultaneous;
    lift.value_fin = -0.1;
    QCOMPARE(formatTasksTsv({rotate, wait, lift}),
             std::string("rotate\t12.5\t5\t0\t50\t18\t0.45\t\t2\n"
                         "wait\tappend\t2.5\t\t\t\t\t500\t1\n"
                         "boom_lift\tsimultan\t\t\t-0.1\t\t\t\t1\n"));
    QVERIFY(formatTasksTsv({}).empty());
    QCOMPARE(std::size(kTsvColumns), std::size_t(9));
    QCOMPARE(kTsvColumns[6], std::string_view("ramp %"));
}

void TestTaskTsv::reads() {
    // A header row, CRLF line ends, empty lines, short rows, padding around the fields.
    const TsvTasks t = parseTasksTsv("task\ttime_ini\tduration\r\n"
                                     "rotate\t12,5\t5\t0\t50\t18\t0.45\t\t2\r\n"
                                     "\r\n"
                                     "  \t \n"
                                     " boom_lift \t simultaneous \t 3 \n"
                                     "wait\t\t2\n"
                                     "wait\tsimultan\n");
    QVERIFY2(t.ok(), qPrintable(errorsOf(t).join(QLatin1Char('\n'))));
    QCOMPARE(t.tasks.size(), std::size_t(4));
    const Task& r = t.tasks[0];
    QCOMPARE(r.name, std::string("rotate"));
    QCOMPARE(r.start, StartMode::Absolute);
    QCOMPARE(r.time_ini_s, 12.5);
    QCOMPARE(r.duration_s, std::optional<double>(5));
    QCOMPARE(r.value_ini, std::optional<double>(0));
    QCOMPARE(r.value_fin, std::optional<double>(50));
    QCOMPARE(r.velocity_max, std::optional<double>(18));
    QCOMPARE(r.ramp, std::optional<double>(0.45));
    QVERIFY(!r.load_kg);
    QCOMPARE(r.repeats, 2);
    QCOMPARE(t.tasks[1].name, std::string("boom_lift"));
    QCOMPARE(t.tasks[1].start, StartMode::Simultaneous);
    QCOMPARE(t.tasks[1].duration_s, std::optional<double>(3));
    QVERIFY(!t.tasks[1].value_ini);
    QCOMPARE(t.tasks[1].repeats, 1);
    QCOMPARE(t.tasks[2].start, StartMode::Append); // an empty start is "append"
    QCOMPARE(t.tasks[3].start, StartMode::Simultaneous);
    QVERIFY(!t.tasks[3].duration_s);
    // A header row counts only as the first line: later, "task" is a task name.
    QCOMPARE(parseTasksTsv("wait\t\t1\ntask\t\t1\n").tasks.size(), std::size_t(2));
}

void TestTaskTsv::numbers_data() {
    QTest::addColumn<QString>("field");
    QTest::addColumn<bool>("ok");
    QTest::addColumn<double>("value");
    QTest::newRow("integer") << "7" << true << 7.0;
    QTest::newRow("plus") << "+7" << true << 7.0;
    QTest::newRow("minus") << "-7.25" << true << -7.25;
    QTest::newRow("exponent") << "1.5e3" << true << 1500.0;
    QTest::newRow("leading point") << ".5" << true << 0.5;
    QTest::newRow("trailing point") << "5." << true << 5.0;
    QTest::newRow("decimal comma") << "0,25" << true << 0.25;
    QTest::newRow("no-break spaces") << QString::fromUtf8("\u00a03\u00a0") << true << 3.0;
    QTest::newRow("two commas") << "1,000,5" << false << 0.0;
    QTest::newRow("comma and point") << "1,000.5" << false << 0.0;
    QTest::newRow("plus minus") << "+-5" << false << 0.0;
    QTest::newRow("word") << "five" << false << 0.0;
    QTest::newRow("unit") << "5 s" << false << 0.0;
    QTest::newRow("infinite") << "inf" << false << 0.0;
    QTest::newRow("nan") << "nan" << false << 0.0;
    QTest::newRow("overflow") << "1e400" << false << 0.0;
    QTest::newRow("hex") << "0x10" << false << 0.0;
}

void TestTaskTsv::numbers() {
    QFETCH(QString, field);
    QFETCH(bool, ok);
    QFETCH(double, value);
    const TsvTasks t = parseTasksTsv(("wait\tappend\t" + field + "\n").toStdString());
    QCOMPARE(t.ok(), ok);
    if (ok)
        QCOMPARE(*t.tasks.front().duration_s, value);
    else
        QCOMPARE(errorsOf(t),
                 QStringList{QStringLiteral("line 1, column 3 (duration): \"%1\" is not a number")
                                 .arg(field.trimmed())});
}

void TestTaskTsv::taskNames() {
    // The resolver sees the trimmed first field and names the task; without one the field is
    // the name.
    QStringList seen;
    const TsvTasks t = parseTasksTsv(" Boom lift \t\t2\nrotate\t\t2\n", [&](const std::string& f) {
        seen << QString::fromStdString(f);
        return f == "Boom lift" ? std::string("boom_lift") : std::string();
    });
    QCOMPARE(seen, (QStringList{"Boom lift", "rotate"}));
    QCOMPARE(t.tasks.size(), std::size_t(1));
    QCOMPARE(t.tasks[0].name, std::string("boom_lift"));
    QCOMPARE(errorsOf(t),
             QStringList{QStringLiteral("line 2: \"rotate\" is not a task of this machine")});
    QCOMPARE(parseTasksTsv("Boom lift\t\t2\n").tasks.front().name, std::string("Boom lift"));
}

void TestTaskTsv::errors_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QStringList>("errors");
    QTest::newRow("bad start") << "wait\tsoon\t2"
                               << QStringList{
                                      "line 1, column 2 (time_ini): \"soon\" is not a start "
                                      "time, \"append\" or \"simultan\""};
    QTest::newRow("too many columns")
        << "wait\tappend\t2\t1\t2\t3\t4\t5\t6\t7"
        << QStringList{"line 1: 10 columns, but a task row has at most 9 (task, time_ini, "
                       "duration, value_ini, value_fin, velocity_max, ramp %, load, "
                       "task_repeats)"};
    QTest::newRow("fractional repeats")
        << "wait\tappend\t2\t\t\t\t\t\t1.5"
        << QStringList{"line 1, column 9 (task_repeats): must be a whole number ≥ 1, got 1.5"};
    QTest::newRow("zero repeats")
        << "wait\tappend\t2\t\t\t\t\t\t0"
        << QStringList{"line 1, column 9 (task_repeats): must be a whole number ≥ 1, got 0"};
    QTest::newRow("two bad numbers, line 3")
        << "wait\t\t1\n\nrotate\t\tx\t\t\t\ty"
        << QStringList{"line 3, column 3 (duration): \"x\" is not a number",
                       "line 3, column 7 (ramp %): \"y\" is not a number"};
    QTest::newRow("nothing") << "\n \r\n" << QStringList{"the clipboard holds no task rows"};
    QTest::newRow("only a header")
        << "task\ttime_ini" << QStringList{"the clipboard holds no task rows"};
}

void TestTaskTsv::errors() {
    QFETCH(QString, text);
    QFETCH(QStringList, errors);
    const TsvTasks t = parseTasksTsv(text.toStdString());
    QVERIFY(!t.ok());
    QCOMPARE(errorsOf(t), errors);
}

QTEST_APPLESS_MAIN(TestTaskTsv)
#include "test_tasktsv.moc"
