#include "tasktsv.h"

#include "core/numberformat.h"
#include "core/text.h"

#include <charconv>
#include <cmath>
#include <optional>

namespace lpg {

namespace {

constexpr std::size_t kColumns = std::size(kTsvColumns);

//! Length of the white-space character (Unicode White_Space, as QChar::isSpace) that starts at
//! `s[i]`, 0 if none.
std::size_t spaceAt(std::string_view s, std::size_t i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == ' ' || (c >= '\t' && c <= '\r'))
        return 1;
    const auto at = [&](std::size_t k) {
        return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0;
    };
    if (c == 0xC2 && (at(1) == 0x85 || at(1) == 0xA0)) // U+0085, U+00A0
        return 2;
    if (c == 0xE1 && at(1) == 0x9A && at(2) == 0x80) // U+1680
        return 3;
    if (c == 0xE2 && at(1) == 0x80 &&
        ((at(2) >= 0x80 && at(2) <= 0x8A) || at(2) == 0xA8 || at(2) == 0xA9 || at(2) == 0xAF))
        return 3;                                    // U+2000…U+200A, U+2028, U+2029, U+202F
    if (c == 0xE2 && at(1) == 0x81 && at(2) == 0x9F) // U+205F
        return 3;
    if (c == 0xE3 && at(1) == 0x80 && at(2) == 0x80) // U+3000
        return 3;
    return 0;
}

//! Length of the white-space character that ends just before `s[end]`, 0 if none.
std::size_t spaceBefore(std::string_view s, std::size_t end) {
    for (std::size_t len = 1; len <= 3 && len <= end; ++len)
        if (spaceAt(s, end - len) == len)
            return len;
    return 0;
}

std::string_view trimmed(std::string_view s) {
    std::size_t b = 0;
    while (b < s.size())
        if (const std::size_t n = spaceAt(s, b))
            b += n;
        else
            break;
    std::size_t e = s.size();
    while (e > b)
        if (const std::size_t n = spaceBefore(s, e))
            e -= n;
        else
            break;
    return s.substr(b, e - b);
}

std::vector<std::string_view> split(std::string_view s, char separator) {
    std::vector<std::string_view> out;
    std::size_t from = 0;
    for (;;) {
        const std::size_t at = s.find(separator, from);
        out.push_back(
            s.substr(from, at == std::string_view::npos ? std::string_view::npos : at - from));
        if (at == std::string_view::npos)
            return out;
        from = at + 1;
    }
}

std::string number(const std::optional<double>& v) {
    if (!v || !std::isfinite(*v))
        return {};
    return formatNumber(*v); // shortest round trip
}

//! C-locale number; a lone decimal comma (German spreadsheets) is accepted too. Empty text is
//! "unset" (ok, nullopt).
std::optional<double> parseNumber(std::string_view field, bool& ok) {
    std::string text(trimmed(field));
    ok = true;
    if (text.empty())
        return std::nullopt;
    if (text.find('.') == std::string::npos) {
        const std::size_t comma = text.find(',');
        if (comma != std::string::npos && text.find(',', comma + 1) == std::string::npos)
            text[comma] = '.';
    }
    const char* b = text.data();
    const char* e = b + text.size();
    if (*b == '+' && e - b > 1 && b[1] != '-') // from_chars takes no leading '+'
        ++b;
    double v = 0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e || !std::isfinite(v)) {
        ok = false;
        return std::nullopt;
    }
    return v;
}

std::string join(std::string_view separator) {
    std::string out;
    for (std::string_view c : kTsvColumns) {
        if (!out.empty())
            out += separator;
        out += c;
    }
    return out;
}

} // namespace

std::string formatTasksTsv(const std::vector<Task>& tasks) {
    std::string out;
    for (const Task& t : tasks) {
        const std::string start = t.start == StartMode::Absolute
                                      ? number(t.time_ini_s)
                                      : std::string(startKeyword(t.start));
        const std::string fields[] = {t.name,
                                      start,
                                      number(t.duration_s),
                                      number(t.value_ini),
                                      number(t.value_fin),
                                      number(t.velocity_max),
                                      number(t.ramp),
                                      number(t.load_kg),
                                      std::to_string(t.repeats)};
        static_assert(std::size(fields) == kColumns);
        for (std::size_t i = 0; i < kColumns; ++i) {
            if (i > 0)
                out += '\t';
            out += fields[i];
        }
        out += '\n';
    }
    return out;
}

TsvTasks parseTasksTsv(std::string_view text, const TaskNameResolver& resolve) {
    TsvTasks out;
    const std::vector<std::string_view> lines = split(text, '\n');
    for (std::size_t li = 0; li < lines.size(); ++li) {
        std::string_view line = lines[li];
        if (line.ends_with('\r'))
            line.remove_suffix(1);
        if (trimmed(line).empty())
            continue;
        const std::vector<std::string_view> f = split(line, '\t');
        const std::string lineNo = std::to_string(li + 1);
        if (li == 0 && trimmed(f.front()) == kTsvColumns[0])
            continue; // a header row copied along from a spreadsheet
        if (f.size() > kColumns) {
            out.errors.push_back(substitute(
                translate("TaskClipboard",
                          "line %1: %2 columns, but a task row has at most %3 (%4)"),
                {lineNo, std::to_string(f.size()), std::to_string(kColumns), join(", ")}));
            continue;
        }
        Task t;
        const std::string nameField(trimmed(f[0]));
        t.name = resolve ? resolve(nameField) : nameField;
        if (t.name.empty()) {
            out.errors.push_back(substitute(
                translate("TaskClipboard", "line %1: \"%2\" is not a task of this machine"),
                {lineNo, nameField}));
            continue;
        }
        const auto field = [&](std::size_t i) {
            return i < f.size() ? trimmed(f[i]) : std::string_view();
        };
        const auto num = [&](std::size_t i, std::optional<double>& slot) {
            bool ok = true;
            slot = parseNumber(field(i), ok);
            if (!ok)
                out.errors.push_back(substitute(
                    translate("TaskClipboard", "line %1, column %2 (%3): \"%4\" is not a number"),
                    {lineNo, std::to_string(i + 1), kTsvColumns[i], field(i)}));
        };
        const std::string_view start = field(1);
        if (start.empty()) {
            t.start = StartMode::Append;
        } else if (const std::optional<StartMode> mode = startModeOf(start)) {
            t.start = *mode;
        } else {
            bool ok = true;
            const auto v = parseNumber(start, ok);
            if (!ok || !v)
                out.errors.push_back(substitute(
                    translate("TaskClipboard",
                              "line %1, column 2 (time_ini): \"%2\" is not a start time, "
                              "\"append\" or \"simultan\""),
                    {lineNo, start}));
            t.start = StartMode::Absolute;
            t.time_ini_s = v.value_or(0);
        }
        num(2, t.duration_s);
        num(3, t.value_ini);
        num(4, t.value_fin);
        num(5, t.velocity_max);
        num(6, t.ramp);
        num(7, t.load_kg);
        std::optional<double> repeats;
        num(8, repeats);
        if (repeats) {
            if (*repeats < 1 || *repeats != std::floor(*repeats) || *repeats > 1e6)
                out.errors.push_back(substitute(
                    translate("TaskClipboard", "line %1, column 9 (task_repeats): must be a whole "
                                               "number ≥ 1, got %2"),
                    {lineNo, field(8)}));
            else
                t.repeats = static_cast<int>(*repeats);
        }
        out.tasks.push_back(std::move(t));
    }
    if (out.tasks.empty() && out.errors.empty())
        out.errors.push_back(translate("TaskClipboard", "the clipboard holds no task rows"));
    return out;
}

} // namespace lpg
