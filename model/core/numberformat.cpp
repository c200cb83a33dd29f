#include "numberformat.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace lpg {

void appendShortest(std::string& out, double value) {
    if (value == 0.0) {
        out += '0';
        return;
    }
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, res.ptr);
}

namespace {

std::atomic<char> g_decimalMark{'.'};

std::string withMark(std::string s) {
    const char mark = g_decimalMark.load(std::memory_order_relaxed);
    if (mark != '.')
        std::replace(s.begin(), s.end(), '.', mark);
    return s;
}

} // namespace

void setMessageDecimalMark(char mark) {
    g_decimalMark.store(mark, std::memory_order_relaxed);
}

char messageDecimalMark() {
    return g_decimalMark.load(std::memory_order_relaxed);
}

std::string formatNumber(double value) {
    if (std::isnan(value))
        return "nan";
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    std::string s;
    appendShortest(s, value);
    return withMark(std::move(s));
}

std::string formatRounded(double value, int significant) {
    return withMark(formatRoundedPoint(value, significant));
}

std::string formatRoundedPoint(double value, int significant) {
    if (!std::isfinite(value))
        return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    if (value == 0.0)
        return "0";
    char buf[64];
    const int magnitude = static_cast<int>(std::floor(std::log10(std::fabs(value))));
    const int decimals = std::max(0, significant - 1 - magnitude);
    if (magnitude >= 15 || magnitude < -5) {
        std::snprintf(buf, sizeof buf, "%.*g", significant, value);
        return buf;
    }
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
        while (!s.empty() && s.back() == '0')
            s.pop_back();
        if (!s.empty() && s.back() == '.')
            s.pop_back();
    }
    if (s == "-0")
        s = "0";
    return s;
}

} // namespace lpg
