#pragma once

// File → Export CSV Report: asks for the file and the CSV format, then writes the time series
// and the summary next to it (reportexport.h) on a worker thread (QtConcurrent), behind a
// window-modal progress dialog with Cancel that appears when the writing takes more than a
// moment (an 8-hour plan is about 900 MB of CSV).

#include <QObject>
#include <QString>

class QWidget;

namespace lpg::ui {

class PlanDocument;

class ReportExporter : public QObject {
    Q_OBJECT

public:
    //! `window` is the parent of the dialogs.
    ReportExporter(PlanDocument* document, QWidget* window);

    //! Writes the reports of the document's current computation (waits for it) to `path` and
    //! summaryPathFor(path), in the German CSV format if `germanFormat`. Returns when they are
    //! written or the user cancelled; false + a message naming the file and the problem.
    bool exportCsv(const QString& path, bool germanFormat, QString& error);
    //! How long an export runs before its progress dialog appears (tests set 0).
    void setProgressDelay(int milliseconds) { progressDelay_ = milliseconds; }

    //! The menu action: asks for the file (`suggestion` first) and the format, exports, shows
    //! problems in a dialog.
    void exportWithDialog(const QString& suggestion);

signals:
    //! A line for the status bar, shown for `timeoutMs`.
    void statusMessage(const QString& text, int timeoutMs);

private:
    PlanDocument* document_;
    QWidget* window_;
    int progressDelay_ = 400; //!< [ms]
};

} // namespace lpg::ui
