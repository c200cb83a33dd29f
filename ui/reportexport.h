#pragma once

#include "io/csvwriter.h"

#include <QString>

namespace lpg::ui {

class PlanDocument;

//! What File → Export CSV Report writes.
struct ReportOptions {
    QString timeSeriesPath; //!< the time-series CSV (model.md §8 columns)
    io::CsvFormat format;   //!< "," and "." or, for German spreadsheets, ";" and ","
};

//! Writes the reports of the document's current computation (waits for it). Today that is the
//! time series, identical to `lpg-cli run PLAN --csv FILE` (with --locale de for the German
//! format). The summary CSV of model.md §8 is not written yet: it will be added here, next to
//! the time series, when the core provides the Summary. Returns false with a one-line reason.
bool exportReports(PlanDocument& document, const ReportOptions& options, QString& error);

} // namespace lpg::ui
