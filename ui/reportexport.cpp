#include "reportexport.h"

#include "plandocument.h"

#include "io/summarywriter.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace lpg::ui {

bool exportReports(PlanDocument& document, const ReportOptions& options, QString& error) {
    if (!document.waitForComputation()) {
        error = QCoreApplication::translate("ReportExport", "the computation did not finish");
        return false;
    }
    const auto computation = document.computation();
    if (!computation || !computation->ok()) {
        error = QCoreApplication::translate(
            "ReportExport", "the plan has errors (see the plan check); nothing was written");
        return false;
    }
    return writeReports(*computation, document.plan(), options, error);
}

bool writeReports(const Computation& computation, const Plan& plan, const ReportOptions& options,
                  QString& error, const io::CsvProgress& progress) {
    if (!computation.ok()) {
        error = QCoreApplication::translate(
            "ReportExport", "the plan has errors (see the plan check); nothing was written");
        return false;
    }
    if (computation.profile.size == 0) {
        error = QCoreApplication::translate("ReportExport", "the profile is empty");
        return false;
    }
    std::string why;
    if (!io::writeProfileCsv(computation.profile, options.timeSeriesPath.toStdString(),
                             options.format, why, progress)) {
        error = QString::fromStdString(why);
        return false;
    }
    if (!options.summaryPath.isEmpty() &&
        !io::writeSummary(options.summaryPath.toStdString(), plan, computation.summary,
                          computation.messages, options.format, why)) {
        error = QString::fromStdString(why);
        return false;
    }
    return true;
}

QString summaryPathFor(const QString& timeSeriesPath) {
    const QFileInfo info(timeSeriesPath);
    const QString suffix = info.suffix().isEmpty() ? QStringLiteral("csv") : info.suffix();
    return info.dir().filePath(info.completeBaseName() + QStringLiteral("_summary.") + suffix);
}

} // namespace lpg::ui
