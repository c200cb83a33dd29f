// The bad-input corpus (tests/data/bad/, expected messages in expected.tsv): `lpg-cli` exits
// non-zero with the expected message, writes no output file, and stays within a second of CPU
// time and 1 GiB of memory on every input — including a plan of 10⁶ tasks and 10⁵ nesting
// levels generated here.

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true; // ASan reserves terabytes of address space and runs slower
#else
constexpr bool kSanitized = false;
#endif

struct Run {
    int exitCode = -1;
    QByteArray stderrText;
    double cpuSeconds = 0; //!< user + system time of the child [s]
    long maxRssKiB = 0;    //!< peak resident set size of the child [KiB]
};

//! Runs lpg-cli with `args`; the child gets RLIMIT_AS = 1 GiB (not under ASan).
Run runCli(const QStringList& args, const QString& workDir) {
    const QByteArray exe = QByteArray(LPG_BINARY_DIR) + "/bin/lpg-cli";
    std::vector<QByteArray> storage;
    storage.push_back(exe);
    for (const QString& a : args)
        storage.push_back(a.toLocal8Bit());
    std::vector<char*> argv;
    for (QByteArray& s : storage)
        argv.push_back(s.data());
    argv.push_back(nullptr);
    const QByteArray errPath = QDir(workDir).filePath(QStringLiteral("stderr.txt")).toLocal8Bit();

    Run r;
    const pid_t pid = fork();
    if (pid == 0) {
        if (!kSanitized) {
            rlimit limit{1ul << 30, 1ul << 30};
            setrlimit(RLIMIT_AS, &limit);
        }
        const int fd = ::open(errPath.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 2);
            ::close(fd);
        }
        const int devnull = ::open("/dev/null", O_WRONLY);
        if (devnull >= 0)
            dup2(devnull, 1);
        if (chdir(workDir.toLocal8Bit().constData()) != 0)
            _exit(126);
        execv(exe.constData(), argv.data());
        _exit(127);
    }
    int status = 0;
    rusage usage{};
    if (pid > 0 && wait4(pid, &status, 0, &usage) == pid) {
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        r.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
        r.maxRssKiB = usage.ru_maxrss;
    }
    QFile err(QString::fromLocal8Bit(errPath));
    if (err.open(QIODevice::ReadOnly))
        r.stderrText = err.readAll();
    return r;
}

} // namespace

class TestBadInput : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void corpus_data();
    void corpus();
    void generated_data();
    void generated();

private:
    void check(const QString& file, int expectedExit, const QString& expectedMessage);
    QTemporaryDir tmp_;
};

void TestBadInput::initTestCase() {
    QVERIFY(tmp_.isValid());
    qputenv("LPG_DATA_DIR", QByteArray(LPG_BINARY_DIR) + "/share/lpg");
}

void TestBadInput::corpus_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    QFile manifest(QStringLiteral(LPG_TEST_DATA_DIR "/bad/expected.tsv"));
    QVERIFY(manifest.open(QIODevice::ReadOnly | QIODevice::Text));
    int rows = 0;
    while (!manifest.atEnd()) {
        const QString line = QString::fromUtf8(manifest.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        const QStringList f = line.split(QLatin1Char('\t'));
        QCOMPARE(f.size(), 3);
        QTest::newRow(qPrintable(f[0]))
            << QStringLiteral(LPG_TEST_DATA_DIR "/bad/") + f[0] << f[1].toInt() << f[2];
        ++rows;
    }
    QVERIFY2(rows >= 40, "the issue asks for at least 40 malformed plans and machines");
}

void TestBadInput::corpus() {
    QFETCH(QString, file);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    check(file, exitCode, message);
}

void TestBadInput::generated_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    // 10⁶ tasks (≈ 66 MB): rejected while it is read, with bounded memory.
    const QString million = tmp_.filePath(QStringLiteral("million_tasks.lpg.json"));
    {
        QFile f(million);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format": "lpg-plan", "version": 1, "name": "a million tasks", )"
                R"("machine": {"preset": "material_handler_35t"}, "task_list": [)");
        const QByteArray task =
            R"({"task": "wait", "params": {"time_ini": "append", "duration": 1}})";
        QByteArray chunk;
        for (int i = 0; i < 1000; ++i)
            chunk += (i ? "," : "") + task;
        for (int i = 0; i < 1000; ++i) {
            if (i)
                f.write(",");
            f.write(chunk);
        }
        f.write("]}");
    }
    QTest::newRow("10^6 tasks") << million << 1
                                << QStringLiteral(
                                       "the plan is too large: a list has more than 200000 entries "
                                       "(LPG plans hold at most 200000 tasks)");
    // 10⁵ levels of nesting: no stack overflow.
    const QString deep = tmp_.filePath(QStringLiteral("deep.lpg.json"));
    {
        QFile f(deep);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(100000, '[') + QByteArray(100000, ']'));
    }
    QTest::newRow("10^5 levels") << deep << 1 << QStringLiteral("nesting is deeper than 64 levels");
}

void TestBadInput::generated() {
    QFETCH(QString, file);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    check(file, exitCode, message);
}

void TestBadInput::check(const QString& file, int expectedExit, const QString& expectedMessage) {
    QDir work(tmp_.path());
    const QString sub = QStringLiteral("run-") + QFileInfo(file).fileName();
    QVERIFY(work.mkpath(sub));
    work.cd(sub);
    const bool listing = file.endsWith(QLatin1String(".txt"));
    const QString out =
        work.filePath(listing ? QStringLiteral("out.lpg.json") : QStringLiteral("out.csv"));
    const QString summary = work.filePath(QStringLiteral("summary.csv"));
    QStringList args;
    if (listing)
        args << QStringLiteral("import") << file << QStringLiteral("--machine")
             << QStringLiteral("material_handler_35t") << QStringLiteral("-o") << out;
    else
        args << QStringLiteral("run") << file << QStringLiteral("--csv") << out
             << QStringLiteral("--summary") << summary;
    const Run r = runCli(args, work.path());

    QVERIFY2(r.exitCode != 0, "bad input must exit non-zero");
    QCOMPARE(r.exitCode, expectedExit);
    const QString err = QString::fromUtf8(r.stderrText);
    QVERIFY2(err.contains(expectedMessage),
             qPrintable(QStringLiteral("expected «%1» in:\n%2").arg(expectedMessage, err)));
    // One problem per line, each a complete "error: …" reason.
    QVERIFY2(err.startsWith(QLatin1String("error: ")), qPrintable(err));
    // Nothing written, not even an empty or partial file.
    QVERIFY2(!QFileInfo::exists(out), qPrintable(out));
    QVERIFY2(!QFileInfo::exists(summary), qPrintable(summary));
    const QStringList left = work.entryList(QDir::Files | QDir::Hidden);
    QCOMPARE(left, QStringList{QStringLiteral("stderr.txt")});
    // At most a second of CPU and 1 GiB (the child runs under RLIMIT_AS = 1 GiB, so more would
    // have failed above). Sanitized builds are several times slower: no time limit there.
    QVERIFY2(r.maxRssKiB < (1l << 20),
             qPrintable(QStringLiteral("peak RSS %1 KiB").arg(r.maxRssKiB)));
    if (!kSanitized)
        QVERIFY2(r.cpuSeconds < 1.0, qPrintable(QStringLiteral("%1 s of CPU").arg(r.cpuSeconds)));
}

QTEST_APPLESS_MAIN(TestBadInput)
#include "test_badinput.moc"
