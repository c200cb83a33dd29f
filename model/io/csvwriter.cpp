#include "csvwriter.h"

#include "core/numberformat.h"
#include "core/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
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

CsvWriter::CsvWriter(ChunkWriter out, CsvFormat format, const ActiveTasks* active)
    : out_(std::move(out))
    , format_(format)
    , active_(active) {
    buffer_.reserve(1u << 22);
    buffer_.resize(1u << 22); // used_ counts the text in it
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
    if (buffer_.size() < used_ + header.size())
        buffer_.resize(used_ + header.size());
    std::memcpy(buffer_.data() + used_, header.data(), header.size());
    used_ += header.size();
}

bool CsvWriter::format(std::size_t k0, std::size_t n, const std::vector<const double*>& cols,
                       std::string& out, std::size_t& used, std::string& error) const {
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
    // At most 24 characters per number plus the separator.
    const std::size_t rowMax = nc * 26 + longestSet + 4;
    // The buffer only grows (a resize would zero-fill the worst case of every row each time).
    const std::size_t start = used;
    if (out.size() < start + n * rowMax)
        out.resize(start + n * rowMax);
    char* p = out.data() + start;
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
            p = formatCsvNumber(p, v, dec);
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
    used = static_cast<std::size_t>(p - out.data());
    return true;
}

void CsvWriter::consume(std::size_t k0, std::size_t n, const std::vector<const double*>& cols) {
    if (failed_)
        return;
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
    std::string text;
    std::size_t used = 0; //!< bytes of text that are the block's rows
    std::string error;
    bool ok = true;
};
} // namespace

std::string CsvWriter::takeBuffer() const {
    // Text buffers go round: a fresh multi-megabyte buffer per block would cost its page faults
    // every time (more than the formatting on a VM).
    const std::lock_guard lock(poolMutex_);
    if (pool_.empty())
        return {};
    std::string s = std::move(pool_.back());
    pool_.pop_back();
    return s; // its size is kept: format() writes from the start and counts what it wrote
}

void CsvWriter::giveBack(std::string&& buffer) {
    const std::lock_guard lock(poolMutex_);
    if (pool_.size() < kPoolSize)
        pool_.push_back(std::move(buffer));
}

std::shared_ptr<void> CsvWriter::prepare(std::size_t k0, std::size_t n,
                                         const std::vector<const double*>& cols) const {
    auto chunk = std::make_shared<PreparedChunk>();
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
        failed_ = true;
        error_ = chunk->error;
        return;
    }
    flush();
    write(chunk->text.data(), chunk->used);
    giveBack(std::move(chunk->text));
}

void CsvWriter::write(const char* data, std::size_t size) {
    if (failed_ || size == 0)
        return;
    if (!out_(data, size)) {
        failed_ = true;
        if (error_.empty())
            error_ = translate("Csv", "write failed");
    }
}

void CsvWriter::flush() {
    if (failed_ || used_ == 0)
        return;
    if (!out_(buffer_.data(), used_)) {
        failed_ = true;
        if (error_.empty())
            error_ = translate("Csv", "write failed");
    }
    used_ = 0;
}

bool CsvWriter::finish() {
    flush();
    return !failed_;
}

bool writeProfileCsv(const Profile& profile, const std::string& path, CsvFormat format,
                     std::string& error) {
    return writeFileAtomically(
        path,
        [&](const ChunkWriter& w) {
            CsvWriter csv(w, format, &profile.active);
            Schedule dummy;
            csv.begin(profile.layout, dummy);
            const std::size_t B = 8192;
            std::vector<const double*> cols(profile.columns.size());
            for (std::size_t k0 = 0; k0 < profile.size; k0 += B) {
                for (std::size_t c = 0; c < cols.size(); ++c)
                    cols[c] = profile.columns[c].data() + k0;
                csv.consume(k0, std::min(B, profile.size - k0), cols);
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
