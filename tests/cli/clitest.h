#pragma once

// Shared by the lpg-cli suites: run the program (LPG_DATA_DIR set to the build's data unless
// the environment names one), read and write files.

#include <QtTest>

#include <QByteArray>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace lpgtest {

const QString kCliBinary = QStringLiteral(LPG_BINARY_DIR "/bin/lpg-cli");

struct CliResult {
    int code = -1; //!< exit code, -1 if the program crashed or did not finish
    QString out;
    QString err;
    QStringList errLines() const { return err.split(QLatin1Char('\n'), Qt::SkipEmptyParts); }
};

//! lpg-cli with `args` in `workDir` (the current directory if empty).
inline CliResult runCli(const QStringList& args, const QString& workDir = {},
                        int timeoutMs = 120000) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (!env.contains(QStringLiteral("LPG_DATA_DIR")))
        env.insert(QStringLiteral("LPG_DATA_DIR"), QStringLiteral(LPG_BINARY_DIR "/share/lpg"));
    p.setProcessEnvironment(env);
    if (!workDir.isEmpty())
        p.setWorkingDirectory(workDir);
    p.start(kCliBinary, args);
    CliResult r;
    if (!p.waitForFinished(timeoutMs) || p.exitStatus() != QProcess::NormalExit)
        return r;
    r.code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

inline QByteArray readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

inline void writeFile(const QString& path, const QByteArray& content) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
}

} // namespace lpgtest
