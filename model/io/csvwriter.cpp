#include "csvwriter.h"

#include "core/memory.h"
#include "core/numberformat.h"
#include "core/parallel.h"
#include "core/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>

namespace lpg::io {

namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
//! 10^(i − 4) for i = 0 … 16.
constexpr double kPow10From4[] = {1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1,  1e2,  1e3, 1e4,
                                  1e5,  1e6,  1e7,  1e8,  1e9, 1e10, 1e11, 1e12};
constexpr char kDigits2[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

char* generalFallback(char* p, double v, char decimal) {
    const auto r = std::to_chars(p, p + 32, v, std::chars_format::general, 12);
    if (decimal != '.')
        for (char* q = p; q != r.ptr; ++q)
            if (*q == '.')
                *q = decimal;
    return r.ptr;
}

} // namespace

char* formatCsvNumber(char* p, double v, char decimal) {
    // 12 significant digits, trailing zeros trimmed, like printf's %.12g (exponent form below
    // 1e-4 and from 1e12 on). The printed value is within half a unit of the 12th digit plus one
    // rounding of a multiplication (relative error ≤ 5e-12).
    if (v == 0) {
        *p++ = '0';
        return p;
    }
    if (v < 0) {
        *p++ = '-';
        v = -v;
    }
    if (!(v >= 1e-4 && v < 1e12))
        return generalFallback(p, v, decimal);
    // Decimal exponent e = floor(log10 v), estimated from the binary exponent and corrected.
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const int e2 = static_cast<int>((bits >> 52) & 0x7FF) - 1023; // v = 1.f · 2^e2
    int e = (e2 * 1233) >> 12;                                    // ≈ floor(e2·log10 2)
    if (v >= kPow10From4[e + 1 + 4])                              // e ∈ [−5, 11] here
        ++e;
    const int d = 11 - e; // decimals that give a 12-digit integer, 0 … 15
    std::uint64_t m = static_cast<std::uint64_t>(v * kPow10[d] + 0.5);
    if (m >= 1000000000000ULL) { // rounding carried into a 13th digit
        m = (m + 5) / 10;
        if (++e >= 12)
            return generalFallback(p, v, decimal);
    }
    char buf[12];
    for (int i = 10; i >= 0; i -= 2) {
        const auto r = static_cast<unsigned>(m % 100);
        m /= 100;
        buf[i] = kDigits2[2 * r];
        buf[i + 1] = kDigits2[2 * r + 1];
    }
    const int intDigits = e + 1;
    int last = 12;
    while (last > 1 && last > intDigits && buf[last - 1] == '0')
        --last;
    if (intDigits > 0) {
        std::memcpy(p, buf, static_cast<std::size_t>(intDigits));
        p += intDigits;
        if (last > intDigits) {
            *p++ = decimal;
            std::memcpy(p, buf + intDigits, static_cast<std::size_t>(last - intDigits));
            p += last - intDigits;
        }
    } else {
        *p++ = '0';
        *p++ = decimal;
        for (int i = 0; i < -intDigits; ++i)
            *p++ = '0';
        std::memcpy(p, buf, static_cast<std::size_t>(last));
        p += last;
    }
    return p;
}

void appendCsvText(std::string& out, std::string_view text, char separator) {
    const char special[] = {'"', '\r', '\n', separator, '\0'};
    if (text.find_first_of(special) == std::string_view::npos) {
        out += text;
        return;
    }
    out += '"';
    for (char c : text) {
        if (c == '"')
            out += '"';
        out += c;
    }
    out += '"';
}

bool appendCsvNumber(std::string& out, double v, char decimal) {
    if (!std::isfinite(v))
        return false;
    char buf[40];
    out.append(buf, formatCsvNumber(buf, v, decimal));
    return true;
}

std::string csvHeader(const ChannelLayout& layout, char separator) {
    std::string h;
    for (std::size_t i = 0; i < layout.specs.size(); ++i) {
        if (i > 0)
            h += separator;
        h += layout.specs[i].name;
        if (i == layout.time) {
            h += separator;
            h += "active_tasks";
        }
    }
    return h;
}

void TextBuffer::reserve(std::size_t n, std::size_t keep) {
    if (n <= capacity_)
        return;
    const std::size_t cap = std::max(n, capacity_ + capacity_ / 2);
    std::unique_ptr<char[]> p(new char[cap]); // default-initialised: not zeroed
    adviseHugePages(p.get(), cap);
    if (keep > 0)
        std::memcpy(p.get(), data_.get(), keep);
    data_ = std::move(p);
    capacity_ = cap;
}

CsvWriter::CsvWriter(ChunkWriter out, CsvFormat format, const ActiveTasks* active)
    : out_(std::move(out))
    , format_(format)
    , active_(active) {
    buffer_.reserve(1u << 22); // used_ counts the text in it
}

CsvWriter::~CsvWriter() {
    stopWriter(true);
}

void CsvWriter::begin(const ChannelLayout& layout, const Schedule& schedule) {
    if (!active_) {
        ownActive_ = schedule.activeTasks();
        active_ = &ownActive_;
    }
    scales_.clear();
    names_.clear();
    for (const ChannelSpec& c : layout.specs) {
        scales_.push_back(c.scale);
        names_.push_back(c.name);
    }
    const std::string header = csvHeader(layout, format_.separator) + "\r\n";
    buffer_.reserve(used_ + header.size(), used_);
    std::memcpy(buffer_.data() + used_, header.data(), header.size());
    used_ += header.size();
}

bool CsvWriter::format(std::size_t k0, std::size_t n, const std::vector<const double*>& cols,
                       TextBuffer& out, std::size_t& used, std::string& error) const {
    const char sep = format_.separator;
    const char dec = format_.decimal;
    const std::size_t nc = cols.size();
    const auto& runs = active_->runs;
    std::size_t run = 0;
    {
        std::size_t lo = 0, hi = runs.size();
        while (hi - lo > 1) {
            const std::size_t mid = (lo + hi) / 2;
            if (runs[mid].first_sample <= k0)
                lo = mid;
            else
                hi = mid;
        }
        run = lo;
    }
    std::size_t longestSet = 0;
    for (const std::string& s : active_->sets)
        longestSet = std::max(longestSet, s.size());
    // At most 24 characters per number plus the separator; a repeated number is copied as 32
    // bytes (hence the slack at the end).
    constexpr std::size_t kCopy = 32;
    const std::size_t rowMax = nc * 26 + longestSet + 4;
    const std::size_t start = used;
    out.reserve(start + n * rowMax + kCopy, start);
    char* const base = out.data();
    char* p = base + start;
    // A value equal to the one above it (a joint that holds, a constant inertia …) is copied
    // from the previous row's text instead of formatted again: the previous row is at least
    // 2·nc − 1 > kCopy bytes back, so the fixed-size copy never overlaps.
    thread_local std::vector<double> lastValue;
    thread_local std::vector<std::uint32_t> lastAt;
    thread_local std::vector<std::uint8_t> lastLength;
    lastValue.assign(nc, std::numeric_limits<double>::quiet_NaN()); // equal to nothing
    lastAt.resize(nc);
    lastLength.resize(nc);
    const bool copyRepeats = 2 * nc - 1 > kCopy && n * rowMax < (std::size_t{1} << 32);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = k0 + i;
        while (run + 1 < runs.size() && runs[run + 1].first_sample <= k)
            ++run;
        for (std::size_t c = 0; c < nc; ++c) {
            const double v = cols[c][i] * scales_[c];
            if (!std::isfinite(v)) {
                error = substitute(
                    translate("Csv",
                              "channel %1 is not finite (%2) at t = %3 s; no file was written"),
                    {names_[c], formatNumber(cols[c][i]), formatRounded(cols[0][i])});
                used = start;
                return false;
            }
            if (c > 0)
                *p++ = sep;
            const std::size_t at = static_cast<std::size_t>(p - base) - start;
            if (copyRepeats && v == lastValue[c]) {
                std::memcpy(p, base + start + lastAt[c], kCopy);
                p += lastLength[c];
            } else {
                p = formatCsvNumber(p, v, dec);
                lastValue[c] = v;
                lastLength[c] = static_cast<std::uint8_t>(p - base - start - at);
            }
            lastAt[c] = static_cast<std::uint32_t>(at);
            if (c == 0) {
                *p++ = sep;
                if (!runs.empty()) {
                    const std::string& set = active_->sets[runs[run].set];
                    std::memcpy(p, set.data(), set.size());
                    p += set.size();
                }
            }
        }
        *p++ = '\r';
        *p++ = '\n';
    }
    used = static_cast<std::size_t>(p - base);
    return true;
}

void CsvWriter::consume(std::size_t k0, std::size_t n, const std::vector<const double*>& cols) {
    if (failed_)
        return;
    drain(); // blocks handed to the writer thread come first
    if (!format(k0, n, cols, buffer_, used_, error_)) {
        failed_ = true;
        return;
    }
    if (used_ > (1u << 22))
        flush();
}

namespace {
//! One block formatted by a worker, handed to the writer in order.
struct PreparedChunk {
    TextBuffer text;
    std::size_t used = 0; //!< bytes of text that are the block's rows
    std::string error;
    bool ok = true;
};
} // namespace

TextBuffer CsvWriter::takeBuffer() const {
    // Text buffers go round: a fresh multi-megabyte buffer per block would cost its page faults
    // every time (more than the formatting on a VM).
    const std::lock_guard lock(poolMutex_);
    if (pool_.empty())
        return {};
    TextBuffer b = std::move(pool_.back());
    pool_.pop_back();
    return b;
}

void CsvWriter::giveBack(TextBuffer&& buffer) const {
    const std::lock_guard lock(poolMutex_);
    if (pool_.size() < kPoolSize)
        pool_.push_back(std::move(buffer));
}

std::shared_ptr<void> CsvWriter::prepare(std::size_t k0, std::size_t n,
                                         const std::vector<const double*>& cols) const {
    auto chunk = std::make_shared<PreparedChunk>();
    if (failed_)
        return chunk; // nothing more is written
    chunk->text = takeBuffer();
    chunk->ok = format(k0, n, cols, chunk->text, chunk->used, chunk->error);
    return chunk;
}

void CsvWriter::consumePrepared(std::size_t, std::size_t, const std::vector<const double*>&,
                                std::shared_ptr<void> prepared) {
    if (failed_ || !prepared)
        return;
    auto* chunk = static_cast<PreparedChunk*>(prepared.get());
    if (!chunk->ok) {
        fail(chunk->error);
        return;
    }
    if (!writer_.joinable()) {
        flush(); // the header, before the writer takes over
        if (failed_)
            return;
        writer_ = std::thread([this] { writerLoop(); });
    }
    std::unique_lock lock(queueMutex_);
    queueChanged_.wait(lock, [this] { return queue_.size() < kMaxQueued || failed_; });
    if (failed_)
        return;
    queue_.push_back({std::move(chunk->text), chunk->used});
    queueChanged_.notify_all();
}

void CsvWriter::writerLoop() {
    std::unique_lock lock(queueMutex_);
    while (true) {
        queueChanged_.wait(lock, [this] { return !queue_.empty() || closing_; });
        if (queue_.empty() || discard_)
            return;
        Pending p = std::move(queue_.front());
        queue_.pop_front();
        writing_ = true;
        queueChanged_.notify_all(); // room in the queue
        lock.unlock();
        const bool ok = failed_ || out_(p.text.data(), p.used);
        giveBack(std::move(p.text));
        lock.lock();
        writing_ = false;
        if (!ok && !failed_) {
            failed_ = true;
            if (error_.empty())
                error_ = translate("Csv", "write failed");
        }
        queueChanged_.notify_all();
    }
}

void CsvWriter::drain() {
    if (!writer_.joinable())
        return;
    std::unique_lock lock(queueMutex_);
    queueChanged_.wait(lock, [this] { return queue_.empty() && !writing_; });
}

void CsvWriter::stopWriter(bool discard) {
    if (!writer_.joinable())
        return;
    {
        const std::lock_guard lock(queueMutex_);
        closing_ = true;
        discard_ = discard;
    }
    queueChanged_.notify_all();
    writer_.join();
}

void CsvWriter::fail(const std::string& why) {
    const std::lock_guard lock(queueMutex_);
    if (!failed_) {
        failed_ = true;
        error_ = why;
    }
    queueChanged_.notify_all();
}

void CsvWriter::flush() {
    if (failed_ || used_ == 0)
        return;
    if (!out_(buffer_.data(), used_))
        fail(translate("Csv", "write failed"));
    used_ = 0;
}

bool CsvWriter::finish() {
    stopWriter(false); // writes what is queued
    flush();
    return !failed_;
}

bool writeProfileCsv(const Profile& profile, const std::string& path, CsvFormat format,
                     std::string& error, const CsvProgress& progress) {
    return writeFileAtomically(
        path,
        [&](const ChunkWriter& w) {
            CsvWriter csv(w, format, &profile.active);
            Schedule dummy;
            csv.begin(profile.layout, dummy);
            // Groups of blocks formatted in parallel, handed over in order (the writer thread
            // writes one group while the next is formatted).
            const std::size_t B = 8192;
            const std::size_t blocks = (profile.size + B - 1) / B;
            ThreadPool pool(workerCount(blocks));
            const std::size_t G = 2 * static_cast<std::size_t>(pool.size());
            std::vector<std::shared_ptr<void>> prepared(G);
            auto columnsAt = [&](std::size_t k0) {
                std::vector<const double*> cols(profile.columns.size());
                for (std::size_t c = 0; c < cols.size(); ++c)
                    cols[c] = profile.columns[c].data() + k0;
                return cols;
            };
            for (std::size_t b0 = 0; b0 < blocks; b0 += G) {
                const std::size_t group = std::min(G, blocks - b0);
                pool.run(group, [&](std::size_t g) {
                    const std::size_t k0 = (b0 + g) * B;
                    prepared[g] = csv.prepare(k0, std::min(B, profile.size - k0), columnsAt(k0));
                });
                for (std::size_t g = 0; g < group; ++g) {
                    const std::size_t k0 = (b0 + g) * B;
                    csv.consumePrepared(k0, std::min(B, profile.size - k0), {},
                                        std::move(prepared[g]));
                }
                const std::size_t rows = std::min(profile.size, (b0 + group) * B);
                if (progress && !progress(rows, profile.size)) {
                    error = translate("Csv", "the export was cancelled; no file was written");
                    return false;
                }
            }
            if (!csv.finish()) {
                error = csv.error();
                return false;
            }
            return true;
        },
        error);
}

} // namespace lpg::io
