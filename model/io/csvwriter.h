#pragma once

// Time-series CSV (model.md §8): RFC 4180, UTF-8, one header row; "," and "." by default, or
// ";" and "," for spreadsheets in German locales. Numbers with 12 significant digits (they read
// back to within 1e-12 relative), never nan or inf.

#include "io/files.h"
#include "profile/compute.h"

#include <mutex>
#include <string>
#include <vector>

namespace lpg::io {

struct CsvFormat {
    char separator = ','; //!< field separator
    char decimal = '.';   //!< decimal mark
    static CsvFormat german() { return {';', ','}; }
};

//! Writes a finite number with 12 significant digits (%.12g style) at p; returns the end.
char* formatCsvNumber(char* p, double value, char decimal);

//! Appends one number in CSV form. Returns false if it is not finite.
bool appendCsvNumber(std::string& out, double value, char decimal);

//! Streams the time series to a ChunkWriter as blocks arrive (a BlockSink for compute()).
class CsvWriter : public BlockSink {
public:
    CsvWriter(ChunkWriter out, CsvFormat format, const ActiveTasks* active = nullptr);

    void begin(const ChannelLayout& layout, const Schedule& schedule) override;
    void consume(std::size_t k0, std::size_t n, const std::vector<const double*>& columns) override;
    bool prepares() const override { return true; }
    std::shared_ptr<void> prepare(std::size_t k0, std::size_t n,
                                  const std::vector<const double*>& columns) const override;
    void consumePrepared(std::size_t k0, std::size_t n, const std::vector<const double*>& columns,
                         std::shared_ptr<void> prepared) override;
    //! Flushes the rest; false if a write failed or a value was not finite (see error()).
    bool finish();
    const std::string& error() const { return error_; }

private:
    //! Formats rows k0 … k0+n−1 into `out` from byte `used` on (advancing it); returns false (with
    //! `error`) on a non-finite value.
    bool format(std::size_t k0, std::size_t n, const std::vector<const double*>& columns,
                std::string& out, std::size_t& used, std::string& error) const;
    void write(const char* data, std::size_t size);
    void flush();
    std::string takeBuffer() const;
    void giveBack(std::string&& buffer);
    static constexpr std::size_t kPoolSize = 8;
    ChunkWriter out_;
    CsvFormat format_;
    const ActiveTasks* active_ = nullptr;
    ActiveTasks ownActive_;
    std::vector<double> scales_;
    std::vector<std::string> names_;
    std::string buffer_;
    std::size_t used_ = 0; //!< bytes of buffer_ waiting to be written
    std::string error_;
    bool failed_ = false;
    mutable std::mutex poolMutex_;
    mutable std::vector<std::string> pool_; //!< formatted-text buffers for reuse
};

//! Header line of the time-series CSV for a layout (without the trailing newline).
std::string csvHeader(const ChannelLayout& layout, char separator);

//! Writes a computed profile as CSV, atomically.
bool writeProfileCsv(const Profile& profile, const std::string& path, CsvFormat format,
                     std::string& error);

} // namespace lpg::io
