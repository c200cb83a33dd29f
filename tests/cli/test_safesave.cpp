// Safe files: `lpg-cli run --csv` is killed (SIGKILL) at random moments while it writes a large
// CSV. Afterwards the file under the final name is either the previous file, byte for byte, or
// the complete new one — never a partial file.

#include <QtTest>

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <csignal>
#include <sys/types.h>

class TestSafeSave : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void killDuringExport();

private:
    QProcess* start(const QString& out);
    QTemporaryDir tmp_;
    QString plan_;
};

void TestSafeSave::initTestCase() {
    QVERIFY(tmp_.isValid());
    qputenv("LPG_DATA_DIR", QByteArray(LPG_BINARY_DIR) + "/share/lpg");
    plan_ = QStringLiteral(LPG_BINARY_DIR "/share/lpg/examples/material_handler_cycle.lpg.json");
    QVERIFY(QFileInfo::exists(plan_));
}

QProcess* TestSafeSave::start(const QString& out) {
    auto* p = new QProcess(this);
    // 30 cycles of 31.1 s at 100 Hz: about 93 000 rows, 28 MB.
    p->start(QStringLiteral(LPG_BINARY_DIR "/bin/lpg-cli"),
             {QStringLiteral("run"), plan_, QStringLiteral("--repeat"), QStringLiteral("30"),
              QStringLiteral("--csv"), out, QStringLiteral("-q")});
    return p;
}

void TestSafeSave::killDuringExport() {
    const QString out = tmp_.filePath(QStringLiteral("report.csv"));
    const QByteArray previous = "time_s,active_tasks\r\n0,previous file\r\n";

    // How long a complete export takes here, to spread the kills over it.
    {
        QFile f(out);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(previous);
    }
    QElapsedTimer timer;
    timer.start();
    QProcess* full = start(out);
    QVERIFY(full->waitForFinished(120000));
    QCOMPARE(full->exitCode(), 0);
    const qint64 duration = std::max<qint64>(50, timer.elapsed());
    QFile complete(out);
    QVERIFY(complete.open(QIODevice::ReadOnly));
    const QByteArray newContent = complete.readAll();
    complete.close();
    QVERIFY(newContent.size() > 5'000'000);
    QVERIFY(newContent.endsWith("\r\n"));

    int killedMidway = 0;
    for (int trial = 0; trial < 10; ++trial) {
        QFile f(out);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(previous);
        f.close();
        QProcess* p = start(out);
        QVERIFY(p->waitForStarted());
        const int delay =
            static_cast<int>(QRandomGenerator::global()->bounded(static_cast<quint32>(duration)));
        QTest::qWait(delay);
        // Only a running child: the pid of a finished one is 0, and kill(0) would hit this
        // process's whole group (the test runner with it).
        const qint64 pid = p->processId();
        const bool running = p->state() == QProcess::Running && pid > 0;
        if (running)
            ::kill(static_cast<pid_t>(pid), SIGKILL);
        if (p->state() != QProcess::NotRunning) // (waitForFinished is false for a finished one)
            QVERIFY(p->waitForFinished(30000));
        QFile after(out);
        QVERIFY2(after.open(QIODevice::ReadOnly), "the final name must still hold a file");
        const QByteArray content = after.readAll();
        if (content == previous) {
            ++killedMidway;
        } else {
            // Killed after the rename: then it is the whole new file.
            QVERIFY2(content == newContent,
                     qPrintable(QStringLiteral("trial %1 (kill after %2 ms, running %3): "
                                               "%4 bytes under the final name")
                                    .arg(trial)
                                    .arg(delay)
                                    .arg(running)
                                    .arg(content.size())));
        }
    }
    // Most kills land while the file is being written.
    QVERIFY2(killedMidway >= 4, qPrintable(QString::number(killedMidway)));
}

QTEST_GUILESS_MAIN(TestSafeSave)
#include "test_safesave.moc"
