#include "csvwriter.h"

#include "core/numberformat.h"
#include "core/text.h"

#include <charconv>
#include <cmath>

namespace lpg::io {

bool appendCsvNumber(std::string& out, double v, char decimal) {
    if (v == 0.0) {
        out += '0';
        return true;
    }
    if (!std::isfinite(v))
        return false;
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
    if (decimal != '.')
        for (char* p = buf; p != r.ptr; ++p)
            if (*p == '.')
                *p = decimal;
    out.append(buf, r.ptr);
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
    buffer_ += csvHeader(layout, format_.separator);
    buffer_ += "\r\n";
}

void CsvWriter::consume(std::size_t k0, std::size_t n, const std::vector<const double*>& cols) {
    if (failed_)
        return;
    const char sep = format_.separator;
    const char dec = format_.decimal;
    const std::size_t nc = cols.size();
    // Position in the active-task runs.
    std::size_t run = 0;
    const auto& runs = active_->runs;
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
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = k0 + i;
        while (run + 1 < runs.size() && runs[run + 1].first_sample <= k)
            ++run;
        for (std::size_t c = 0; c < nc; ++c) {
            if (c > 0)
                buffer_ += sep;
            if (!appendCsvNumber(buffer_, cols[c][i] * scales_[c], dec)) {
                failed_ = true;
                error_ = substitute(
                    translate("Csv",
                              "channel %1 is not finite (%2) at t = %3 s; no file was written"),
                    {names_[c], formatNumber(cols[c][i]), formatRounded(cols[0][i])});
                return;
            }
            if (c == 0) {
                buffer_ += sep;
                if (!runs.empty())
                    buffer_ += active_->sets[runs[run].set];
            }
        }
        buffer_ += "\r\n";
        if (buffer_.size() > (1u << 22) - 4096)
            flush();
    }
}

void CsvWriter::flush() {
    if (failed_ || buffer_.empty())
        return;
    if (!out_(buffer_.data(), buffer_.size())) {
        failed_ = true;
        if (error_.empty())
            error_ = translate("Csv", "write failed");
    }
    buffer_.clear();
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
