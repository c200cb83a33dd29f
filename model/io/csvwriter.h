#pragma once

// Time-series CSV (model.md §8): RFC 4180, UTF-8, one header row; "," and "." by default, or
// ";" and "," for spreadsheets in German locales. Numbers with 12 significant digits (they read
// back to within 1e-12 relative), never nan or inf.

#include "io/files.h"
#include "profile/compute.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace lpg::io {

struct CsvFormat {
    char separator = ','; //!< field separator
    char decimal = '.';   //!< decimal mark
    static CsvFormat german() { return {';', ','}; }
};

//! Writes a finite number with 12 significant digits (%.12g style) at p; returns the end.
char* formatCsvNumber(char* p, double value, char decimal);

//! Appends one text field, quoted (RFC 4180) if it holds a quote, a line break or `separator`.
void appendCsvText(std::string& out, std::string_view text, char separator);

//! Appends one number in CSV form. Returns false if it is not finite.
bool appendCsvNumber(std::string& out, double value, char decimal);

//! A growable byte buffer whose new bytes are left uninitialised: a std::string would zero-fill
//! megabytes (and fault in their pages) before each block is formatted over them.
class TextBuffer {
public:
    TextBuffer() = default;
    TextBuffer(TextBuffer&& o) noexcept
        : data_(std::move(o.data_))
        , capacity_(std::exchange(o.capacity_, 0)) {}
    TextBuffer& operator=(TextBuffer&& o) noexcept {
        data_ = std::move(o.data_);
        capacity_ = std::exchange(o.capacity_, 0);
        return *this;
    }
    char* data() { return data_.get(); }
    const char* data() const { return data_.get(); }
    std::size_t capacity() const { return capacity_; }
    //! Makes room for at least `n` bytes, keeping the first `keep` bytes.
    void reserve(std::size_t n, std::size_t keep = 0);

private:
    std::unique_ptr<char[]> data_;
    std::size_t capacity_ = 0;
};

//! Streams the time series to a ChunkWriter as blocks arrive (a BlockSink for compute()).
//! Blocks formatted in parallel (prepare) are written by a writer thread of its own, in order,
//! while the next blocks are computed; the ChunkWriter is called from that thread, one call at
//! a time, and never after finish() or the destructor returned.
class CsvWriter : public BlockSink {
public:
    CsvWriter(ChunkWriter out, CsvFormat format, const ActiveTasks* active = nullptr);
    ~CsvWriter() override;
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    void begin(const ChannelLayout& layout, const Schedule& schedule) override;
    void consume(std::size_t k0, std::size_t n, const std::vector<const double*>& columns) override;
    bool prepares() const override { return true; }
    std::shared_ptr<void> prepare(std::size_t k0, std::size_t n,
                                  const std::vector<const double*>& columns) const override;
    void consumePrepared(std::size_t k0, std::size_t n, const std::vector<const double*>& columns,
                         std::shared_ptr<void> prepared) override;
    //! Writes the rest and waits for the writer; false if a write failed or a value was not
    //! finite (see error()).
    bool finish();
    const std::string& error() const { return error_; }

private:
    //! Formats rows k0 … k0+n−1 into `out` from byte `used` on (advancing it); returns false (with
    //! `error`) on a non-finite value.
    bool format(std::size_t k0, std::size_t n, const std::vector<const double*>& columns,
                TextBuffer& out, std::size_t& used, std::string& error) const;
    void flush();
    void fail(const std::string& why);
    TextBuffer takeBuffer() const;
    void giveBack(TextBuffer&& buffer) const;
    void writerLoop();
    void drain();
    void stopWriter(bool discard);

    struct Pending {
        TextBuffer text;
        std::size_t used = 0;
    };
    static constexpr std::size_t kPoolSize = 20;
    static constexpr std::size_t kMaxQueued = 16; //!< formatted blocks waiting for the writer
    ChunkWriter out_;
    CsvFormat format_;
    const ActiveTasks* active_ = nullptr;
    ActiveTasks ownActive_;
    std::vector<double> scales_;
    std::vector<std::string> names_;
    TextBuffer buffer_;
    std::size_t used_ = 0; //!< bytes of buffer_ waiting to be written
    std::string error_;
    std::atomic<bool> failed_{false};
    mutable std::mutex poolMutex_;
    mutable std::vector<TextBuffer> pool_; //!< formatted-text buffers for reuse
    // The writer thread and its queue.
    std::thread writer_;
    std::mutex queueMutex_;
    std::condition_variable queueChanged_;
    std::deque<Pending> queue_;
    bool writing_ = false; //!< the writer holds a block it has taken from the queue
    bool closing_ = false;
    bool discard_ = false;
};

//! Header line of the time-series CSV for a layout (without the trailing newline).
std::string csvHeader(const ChannelLayout& layout, char separator);

//! Told the rows written so far and the total; returns false to cancel.
using CsvProgress = std::function<bool(std::size_t rows, std::size_t total)>;

//! Writes a computed profile as CSV, atomically. `progress` (optional) is called from the
//! calling thread after every few blocks; if it returns false, nothing is written and `error`
//! says the export was cancelled.
bool writeProfileCsv(const Profile& profile, const std::string& path, CsvFormat format,
                     std::string& error, const CsvProgress& progress = {});

} // namespace lpg::io
