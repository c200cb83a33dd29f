#include "reportexporter.h"

#include "plandocument.h"
#include "preferences.h"
#include "reportexport.h"

#include <QDir>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPromise>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>

namespace lpg::ui {

ReportExporter::ReportExporter(PlanDocument* document, QWidget* window)
    : QObject(window)
    , document_(document)
    , window_(window) {}

bool ReportExporter::exportCsv(const QString& path, bool germanFormat, QString& error) {
    ReportOptions options;
    options.timeSeriesPath = path;
    options.summaryPath = summaryPathFor(path);
    options.format = germanFormat ? io::CsvFormat::german() : io::CsvFormat();
    QString why;
    const auto fail = [&] {
        error = tr("Could not export %1:\n\n%2").arg(QDir::toNativeSeparators(path), why);
        return false;
    };
    const auto computation = document_->waitForComputation() ? document_->computation() : nullptr;
    if (!computation || !computation->ok())
        return exportReports(*document_, options, why) || fail(); // says why
    const Plan plan = document_->plan();
    const std::size_t total = computation->profile.size;
    QProgressDialog progress(tr("Writing %1 …").arg(QFileInfo(path).fileName()), tr("Cancel"), 0,
                             1000, window_);
    progress.setWindowTitle(tr("Export CSV Report"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(progressDelay_);
    progress.setValue(0);
    // Cancel (the button, Escape or cancel()) is seen at the next progress report and passed to
    // the writer as a flag it reads after every few blocks; it then writes no file and says why.
    // (QFuture::cancel() would not do: a future cancelled before the thread pool started it
    // never runs the writer, and nothing would say why.)
    std::atomic<bool> cancelled{false};
    bool written = false;
    QFutureWatcher<void> watcher;
    connect(&watcher, &QFutureWatcherBase::progressValueChanged, &progress, [&](int value) {
        if (progress.wasCanceled())
            cancelled = true;
        else if (!watcher.isFinished())
            progress.setValue(value);
    });
    // exportCsv() returns the result, so it waits here, with the events running (the dialog,
    // its Cancel), until the writer is done.
    QEventLoop loop;
    connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([&](QPromise<void>& promise) {
        promise.setProgressRange(0, 1000);
        written =
            writeReports(*computation, plan, options, why, [&](std::size_t rows, std::size_t) {
                promise.setProgressValue(static_cast<int>(1000.0 * static_cast<double>(rows) /
                                                          static_cast<double>(total)));
                return !cancelled.load();
            });
    }));
    loop.exec();
    progress.reset();
    if (!written)
        return fail();
    emit statusMessage(
        tr("Exported %1 and %2")
            .arg(QDir::toNativeSeparators(path), QDir::toNativeSeparators(options.summaryPath)),
        6000);
    return true;
}

void ReportExporter::exportWithDialog(const QString& suggestion) {
    const QString plain = tr("CSV, comma-separated, decimal point (*.csv)");
    const QString german = tr("CSV for German spreadsheets, semicolon, decimal comma (*.csv)");
    QString selected = preferences::germanCsv.get() ? german : plain;
    QString path = QFileDialog::getSaveFileName(window_, tr("Export CSV Report"), suggestion,
                                                plain + QStringLiteral(";;") + german, &selected);
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1StringView(".csv"), Qt::CaseInsensitive))
        path += QStringLiteral(".csv");
    const bool germanFormat = selected == german;
    preferences::germanCsv.set(germanFormat);
    preferences::lastDirectory.set(QFileInfo(path).absolutePath());
    QString error;
    if (!exportCsv(path, germanFormat, error)) {
        QMessageBox::warning(window_, tr("Export CSV Report"), error);
        return;
    }
    const auto c = document_->computation();
    emit statusMessage(tr("Wrote %1 (%2 rows)")
                           .arg(QDir::toNativeSeparators(path))
                           .arg(c ? static_cast<qulonglong>(c->profile.size) : 0),
                       6000);
}

} // namespace lpg::ui
