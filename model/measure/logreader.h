#pragma once

// Reading a measured log (measurements.md §1): a delimited text file as loggers and HIL rigs
// export it — ',' ';' or tab, decimal point or comma, optional UTF-8 BOM, quoted headers, an
// optional units row, time in s, ms or ISO 8601. Streamed: only the mapped columns are kept,
// as doubles. Qt-free.

#include "core/messages.h"
#include "measure/logmap.h"

#include <string>
#include <vector>

namespace lpg::meas {

//! The mapped columns of a log, in the channels' units.
struct Log {
    std::string path;
    char delimiter = ',', decimal = '.';
    bool units_row = false;
    std::vector<std::string> headers;
    std::vector<double> time;                //!< [s] from the first data row
    std::vector<std::vector<double>> values; //!< per LogMap channel; NaN = a gap (empty or NaN)
    std::size_t rows() const { return time.size(); }
};

//! Reads `path` with `map` (its scale/offset already resolved, see resolveUnits()). Errors name
//! the file, the line (1-based, header and units rows counted) and the column; the log is
//! empty then.
Log readLog(const std::string& path, const LogMap& map, Messages& messages);

//! The first rows of a log as text, for the import dialog: the detected delimiter, decimal mark
//! and header, the units row if there is one.
struct LogPreview {
    char delimiter = ',', decimal = '.';
    std::vector<std::string> headers;
    std::vector<std::string> units; //!< empty without a units row
    std::vector<std::vector<std::string>> rows;
};
LogPreview previewLog(const std::string& path, std::size_t rows, Messages& messages,
                      char delimiter = 0);

//! Parses "2026-05-04T10:00:00.125Z", "2026-05-04 10:00:00", "…+02:00" into seconds since
//! 1970-01-01 (UTC when an offset or Z is given, else the wall time as if it were UTC).
bool parseIso8601(std::string_view s, double& seconds);

} // namespace lpg::meas
