#include "measure/logreader.h"

#include "core/civil.h"
#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>

namespace lpg::meas {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Reads a file line by line in 1 MiB chunks (CRLF and LF); a line stays valid until the next.
//! One buffer, neither zero-filled nor reallocated per chunk (it grows only for a line longer
//! than itself).
class LineReader {
public:
    explicit LineReader(const std::string& path)
        : file_(std::fopen(path.c_str(), "rb"), &std::fclose) {}
    bool ok() const { return file_ != nullptr; }
    int line() const { return line_; }

    bool next(std::string_view& out) {
        for (;;) {
            const char* b = buf_.get() + pos_;
            if (const void* nl = pos_ < end_ ? std::memchr(b, '\n', end_ - pos_) : nullptr) {
                const char* e = static_cast<const char*>(nl);
                out = std::string_view(b, static_cast<std::size_t>(e - b));
                pos_ = static_cast<std::size_t>(e - buf_.get()) + 1;
                return finish(out);
            }
            if (eof_) {
                if (pos_ >= end_)
                    return false;
                out = std::string_view(b, end_ - pos_);
                pos_ = end_;
                return finish(out);
            }
            // The partial line to the front, then fill the rest of the buffer.
            const std::size_t rest = end_ - pos_;
            if (rest == capacity_) {
                const std::size_t bigger = std::max(kChunk, 2 * capacity_);
                std::unique_ptr<char[]> grown(new char[bigger]);
                if (rest > 0)
                    std::memcpy(grown.get(), b, rest);
                buf_ = std::move(grown);
                capacity_ = bigger;
            } else if (rest > 0 && pos_ > 0) {
                std::memmove(buf_.get(), b, rest);
            }
            pos_ = 0;
            end_ = rest;
            const std::size_t want = capacity_ - end_;
            const std::size_t got = std::fread(buf_.get() + end_, 1, want, file_.get());
            end_ += got;
            if (got < want)
                eof_ = true;
        }
    }

private:
    bool finish(std::string_view& out) {
        if (!out.empty() && out.back() == '\r')
            out.remove_suffix(1);
        if (line_ == 0 && out.size() >= 3 && out.substr(0, 3) == "\xEF\xBB\xBF")
            out.remove_prefix(3);
        ++line_;
        return true;
    }
    static constexpr std::size_t kChunk = 1u << 20;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
    std::unique_ptr<char[]> buf_;
    std::size_t capacity_ = 0, pos_ = 0, end_ = 0;
    bool eof_ = false;
    int line_ = 0;
};

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

//! Splits a line into fields (RFC 4180 quotes; "" inside quotes is a quote). Unquoted fields are
//! views into `line`; unescaped quoted ones live in `store`.
void splitFields(std::string_view line, char delim, std::vector<std::string_view>& out,
                 std::vector<std::string>& store) {
    out.clear();
    store.clear();
    store.reserve(8);
    std::size_t i = 0;
    for (;;) {
        if (i < line.size() && line[i] == '"') {
            std::string f;
            std::size_t j = i + 1;
            for (; j < line.size(); ++j) {
                if (line[j] == '"') {
                    if (j + 1 < line.size() && line[j + 1] == '"') {
                        f += '"';
                        ++j;
                    } else {
                        break;
                    }
                } else {
                    f += line[j];
                }
            }
            store.push_back(std::move(f));
            out.emplace_back(store.back());
            const std::size_t d = line.find(delim, j);
            if (d == std::string_view::npos)
                return;
            i = d + 1;
            continue;
        }
        const std::size_t d = line.find(delim, i);
        if (d == std::string_view::npos) {
            out.push_back(trim(line.substr(i)));
            return;
        }
        out.push_back(trim(line.substr(i, d - i)));
        i = d + 1;
    }
}

//! The delimiter of a header line: the most frequent of ';', tab and ',' outside quotes.
char detectDelimiter(std::string_view header) {
    std::size_t semicolon = 0, tab = 0, comma = 0;
    bool quoted = false;
    for (char c : header) {
        if (c == '"')
            quoted = !quoted;
        else if (!quoted)
            semicolon += c == ';', tab += c == '\t', comma += c == ',';
    }
    if (tab >= semicolon && tab >= comma && tab > 0)
        return '\t';
    if (semicolon >= comma && semicolon > 0)
        return ';';
    return ',';
}

enum class Cell { Number, Gap, Bad };

Cell parseCell(std::string_view s, char decimal, double& out) {
    s = trim(s);
    if (s.empty()) {
        out = kNaN;
        return Cell::Gap;
    }
    if (s.size() == 3 && (s[0] == 'n' || s[0] == 'N') && (s[1] == 'a' || s[1] == 'A') &&
        (s[2] == 'n' || s[2] == 'N')) {
        out = kNaN;
        return Cell::Gap;
    }
    if (s.front() == '+')
        s.remove_prefix(1);
    char buf[64];
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (decimal == ',') {
        if (s.size() >= sizeof buf)
            return Cell::Bad;
        for (std::size_t i = 0; i < s.size(); ++i)
            buf[i] = s[i] == ',' ? '.' : s[i];
        first = buf;
        last = buf + s.size();
    }
    const auto r = std::from_chars(first, last, out);
    if (r.ec != std::errc() || r.ptr != last || !std::isfinite(out))
        return Cell::Bad;
    return Cell::Number;
}

int digits(std::string_view s, std::size_t pos, std::size_t n, bool& ok) {
    if (pos + n > s.size()) {
        ok = false;
        return 0;
    }
    int v = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const char c = s[pos + i];
        if (c < '0' || c > '9') {
            ok = false;
            return 0;
        }
        v = v * 10 + (c - '0');
    }
    return v;
}

std::string quoted(std::string_view s) {
    std::string q = "\"";
    q.append(s.substr(0, 40));
    q.append(s.size() > 40 ? "…\"" : "\"");
    return q;
}

} // namespace

bool parseIso8601(std::string_view s, double& seconds) {
    s = trim(s);
    bool ok = true;
    const int y = digits(s, 0, 4, ok);
    if (!ok || s.size() < 19 || s[4] != '-' || s[7] != '-' || (s[10] != 'T' && s[10] != ' ') ||
        s[13] != ':' || s[16] != ':')
        return false;
    const int mo = digits(s, 5, 2, ok), d = digits(s, 8, 2, ok);
    const int h = digits(s, 11, 2, ok), mi = digits(s, 14, 2, ok), se = digits(s, 17, 2, ok);
    if (!ok || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || se > 60)
        return false;
    std::size_t p = 19;
    double frac = 0;
    if (p < s.size() && (s[p] == '.' || s[p] == ',')) {
        double scale = 0.1;
        ++p;
        const std::size_t start = p;
        while (p < s.size() && s[p] >= '0' && s[p] <= '9') {
            frac += (s[p] - '0') * scale;
            scale *= 0.1;
            ++p;
        }
        if (p == start)
            return false;
    }
    int offset = 0;
    if (p < s.size()) {
        if (s[p] == 'Z' && p + 1 == s.size()) {
            ++p;
        } else if (s[p] == '+' || s[p] == '-') {
            const int sign = s[p] == '-' ? -1 : 1;
            const int oh = digits(s, p + 1, 2, ok);
            std::size_t q = p + 3;
            if (q < s.size() && s[q] == ':')
                ++q;
            const int om = digits(s, q, 2, ok);
            if (!ok || q + 2 != s.size())
                return false;
            offset = sign * (oh * 3600 + om * 60);
            p = s.size();
        } else {
            return false;
        }
    }
    if (p != s.size())
        return false;
    const std::int64_t days = civil::daysFromCivil(y, mo, d);
    seconds = static_cast<double>(days * 86400 + h * 3600 + mi * 60 + se - offset) + frac;
    return true;
}

LogPreview previewLog(const std::string& path, std::size_t rows, Messages& messages,
                      char delimiter) {
    LogPreview p;
    LineReader in(path);
    if (!in.ok()) {
        messages.add({Severity::Error,
                      substitute(translate("Measurements", "%1: cannot be read"), {path}), -1, "",
                      std::nullopt, "io.read"});
        return p;
    }
    std::string_view line;
    std::vector<std::string_view> fields;
    std::vector<std::string> store;
    if (!in.next(line)) {
        messages.add({Severity::Error,
                      substitute(translate("Measurements", "%1: the file is empty"), {path}), -1,
                      "", std::nullopt, "log.empty"});
        return p;
    }
    p.delimiter = delimiter ? delimiter : detectDelimiter(line);
    splitFields(line, p.delimiter, fields, store);
    p.headers.assign(fields.begin(), fields.end());
    bool commaSeen = false, pointSeen = false;
    while (p.rows.size() < rows && in.next(line)) {
        splitFields(line, p.delimiter, fields, store);
        std::vector<std::string> row(fields.begin(), fields.end());
        // A units row: the second line, and no cell of it is a number.
        if (in.line() == 2) {
            bool anyNumber = false;
            for (const std::string& c : row) {
                double v = 0;
                anyNumber |=
                    parseCell(c, '.', v) == Cell::Number || parseCell(c, ',', v) == Cell::Number;
            }
            if (!anyNumber && !row.empty()) {
                p.units = row;
                continue;
            }
        }
        for (const std::string& c : row) {
            commaSeen |= c.find(',') != std::string::npos;
            pointSeen |= c.find('.') != std::string::npos;
        }
        p.rows.push_back(std::move(row));
    }
    p.decimal = p.delimiter != ',' && commaSeen && !pointSeen ? ',' : '.';
    return p;
}

Log readLog(const std::string& path, const LogMap& map, Messages& messages) {
    Log log;
    log.path = path;
    const auto fail = [&](int line, const std::string& column, const std::string& text,
                          const char* code) {
        std::string where = path;
        if (line > 0)
            where +=
                ", " + substitute(translate("Measurements", "line %1"), {std::to_string(line)});
        if (!column.empty())
            where += ", " + substitute(translate("Measurements", "column \"%1\""), {column});
        messages.add({Severity::Error, where + ": " + text, -1, column, std::nullopt, code});
        log.time.clear();
        log.values.clear();
    };
    // The delimiter, decimal mark and units row from the first rows.
    Messages previewMessages;
    const LogPreview preview = previewLog(path, 20, previewMessages, map.delimiter);
    if (previewMessages.hasErrors()) {
        messages.append(previewMessages);
        return log;
    }
    log.delimiter = preview.delimiter;
    log.headers = preview.headers;
    log.units_row = !preview.units.empty();
    log.decimal = map.decimal ? map.decimal : preview.decimal;
    // Columns.
    std::vector<std::string_view> names(log.headers.begin(), log.headers.end());
    const auto columnOf = [&](const std::string& name, const std::string& key) -> int {
        const auto it = std::find(log.headers.begin(), log.headers.end(), name);
        if (it != log.headers.end())
            return static_cast<int>(it - log.headers.begin());
        fail(1, name,
             substitute(translate("Measurements", "%1 names a column the log does not have%2"),
                        {key, didYouMean(name, names)}),
             "log.column");
        return -1;
    };
    const int timeCol = columnOf(map.time_column, "time.column");
    std::vector<int> cols;
    for (const MappedChannel& c : map.channels)
        cols.push_back(columnOf(c.column, "channels." + c.channel + ".column"));
    if (messages.hasErrors())
        return log;
    int maxCol = timeCol;
    for (int c : cols)
        maxCol = std::max(maxCol, c);
    LineReader in(path);
    std::string_view line;
    std::vector<std::string_view> fields;
    std::vector<std::string> store;
    in.next(line); // header
    if (log.units_row)
        in.next(line);
    log.values.assign(map.channels.size(), {});
    double t0 = 0, previous = -std::numeric_limits<double>::infinity();
    const double timeScale = map.time_unit == TimeUnit::Milliseconds ? 1e-3 : 1.0;
    // Room for every row, estimated from the file's size and the first rows' length (no
    // reallocation and copy of the columns while they grow; bounded by the shortest row that can
    // hold the mapped columns).
    std::error_code sizeError;
    const auto fileSize = std::filesystem::file_size(path, sizeError);
    std::size_t sampleBytes = 0, sampleRows = 0;
    constexpr std::size_t kSampleRows = 256;
    const auto reserve = [&](std::size_t rows) {
        log.time.reserve(rows);
        for (std::vector<double>& v : log.values)
            v.reserve(rows);
    };
    while (in.next(line)) {
        if (trim(line).empty())
            continue;
        if (!sizeError && sampleRows < kSampleRows) {
            sampleBytes += line.size() + 1;
            if (++sampleRows == kSampleRows) {
                const double perRow = static_cast<double>(sampleBytes) / kSampleRows;
                const double rows = static_cast<double>(fileSize) / perRow * 1.05 + 16;
                const double most =
                    static_cast<double>(fileSize) / static_cast<double>(maxCol + 1) + 16;
                reserve(static_cast<std::size_t>(std::min(rows, most)));
            }
        }
        splitFields(line, log.delimiter, fields, store);
        if (static_cast<int>(fields.size()) <= maxCol) {
            fail(in.line(), std::string(),
                 substitute(translate("Measurements", "the row has %1 columns, the header %2"),
                            {std::to_string(fields.size()), std::to_string(log.headers.size())}),
                 "log.columns");
            return log;
        }
        double t = 0;
        const std::string_view tc = fields[static_cast<std::size_t>(timeCol)];
        if (map.time_unit == TimeUnit::Iso8601) {
            if (!parseIso8601(tc, t)) {
                fail(in.line(), map.time_column,
                     substitute(translate("Measurements",
                                          "%1 is not an ISO 8601 time (2026-05-04T10:00:00.125Z)"),
                                {quoted(tc)}),
                     "log.time");
                return log;
            }
        } else if (parseCell(tc, log.decimal, t) != Cell::Number) {
            fail(in.line(), map.time_column,
                 substitute(translate("Measurements", "the time %1 is not a number"), {quoted(tc)}),
                 "log.time");
            return log;
        }
        t *= timeScale;
        if (log.time.empty())
            t0 = t;
        // Strictly increasing as stored (t − t0): far from t0 two times may round to one.
        if (!(t - t0 > previous - t0)) {
            fail(in.line(), map.time_column,
                 substitute(
                     translate("Measurements", "the time does not increase (%1 s after %2 s)"),
                     {formatNumber(t - t0), formatNumber(previous - t0)}),
                 "log.time_order");
            return log;
        }
        previous = t;
        log.time.push_back(t - t0);
        for (std::size_t c = 0; c < cols.size(); ++c) {
            double v = 0;
            const std::string_view cell = fields[static_cast<std::size_t>(cols[c])];
            const Cell kind = parseCell(cell, log.decimal, v);
            if (kind == Cell::Bad) {
                fail(in.line(), map.channels[c].column,
                     substitute(translate("Measurements", "%1 is not a number"), {quoted(cell)}),
                     "log.number");
                return log;
            }
            log.values[c].push_back(
                kind == Cell::Gap ? kNaN : v * map.channels[c].scale + map.channels[c].offset);
        }
    }
    if (log.time.size() < 2) {
        fail(0, std::string(), translate("Measurements", "the log has fewer than two data rows"),
             "log.empty");
    }
    return log;
}

} // namespace lpg::meas
