#pragma once

#include "io/csvwriter.h"

#include <QString>

namespace lpg::ui {

class PlanDocument;

//! What File → Export CSV Report writes.
struct ReportOptions {
    QString timeSeriesPath; //!< the time-series CSV (model.md §8 columns)
    QString summaryPath;    //!< the summary CSV (per actuator, per task, plan); empty = none
    io::CsvFormat format;   //!< "," and "." or, for German spreadsheets, ";" and ","
};

//! The summary file that goes with a time-series file: "cycle.csv" → "cycle_summary.csv".
QString summaryPathFor(const QString& timeSeriesPath);

//! Writes the reports of the document's current computation (waits for it): the time series and
//! the summary, identical to `lpg-cli run PLAN --csv FILE --summary SUMMARY` (with --locale de
//! for the German format). Each file is written atomically. Returns false with a one-line reason.
bool exportReports(PlanDocument& document, const ReportOptions& options, QString& error);

//! The writing part of exportReports() for a finished computation of `plan`: thread-safe (it
//! touches no document), so it can run off the GUI thread. `progress` is told the time-series
//! rows written; returning false cancels (no file is written).
bool writeReports(const Computation& computation, const Plan& plan, const ReportOptions& options,
                  QString& error, const io::CsvProgress& progress = {});

} // namespace lpg::ui
