#include "reportexport.h"

#include "plandocument.h"

#include <QCoreApplication>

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
    if (computation->profile.size == 0) {
        error = QCoreApplication::translate("ReportExport", "the profile is empty");
        return false;
    }
    std::string why;
    if (!io::writeProfileCsv(computation->profile, options.timeSeriesPath.toStdString(),
                             options.format, why)) {
        error = QString::fromStdString(why);
        return false;
    }
    // The summary CSV (model.md §8: per actuator, per task, plan totals) plugs in here once the
    // core computes the Summary.
    return true;
}

} // namespace lpg::ui
