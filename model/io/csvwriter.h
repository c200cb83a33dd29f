#pragma once

// Time-series CSV (model.md §8): RFC 4180, UTF-8, one header row; "," and "." by default, or
// ";" and "," for spreadsheets in German locales. Numbers with 12 significant digits (they read
// back to within 1e-12 relative), never nan or inf.

#include "io/files.h"
#include "profile/compute.h"

#include <string>

namespace lpg::io {

struct CsvFormat {
    char separator = ','; //!< field separator
    char decimal = '.';   //!< decimal mark
    static CsvFormat german() { return {';', ','}; }
};

//! Appends one number in CSV form. Returns false if it is not finite.
bool appendCsvNumber(std::string& out, double value, char decimal);

//! Streams the time series to a ChunkWriter as blocks arrive (a BlockSink for compute()).
class CsvWriter : public BlockSink {
public:
    CsvWriter(ChunkWriter out, CsvFormat format, const ActiveTasks* active = nullptr);

    void begin(const ChannelLayout& layout, const Schedule& schedule) override;
    void consume(std::size_t k0, std::size_t n, const std::vector<const double*>& columns) override;
    //! Flushes the rest; false if a write failed or a value was not finite (see error()).
    bool finish();
    const std::string& error() const { return error_; }

private:
    void flush();
    ChunkWriter out_;
    CsvFormat format_;
    const ActiveTasks* active_ = nullptr;
    ActiveTasks ownActive_;
    std::vector<double> scales_;
    std::vector<std::string> names_;
    std::string buffer_;
    std::string error_;
    bool failed_ = false;
};

//! Header line of the time-series CSV for a layout (without the trailing newline).
std::string csvHeader(const ChannelLayout& layout, char separator);

//! Writes a computed profile as CSV, atomically.
bool writeProfileCsv(const Profile& profile, const std::string& path, CsvFormat format,
                     std::string& error);

} // namespace lpg::io
