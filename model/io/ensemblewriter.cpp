#include "io/ensemblewriter.h"

#include "io/csvwriter.h"

#include <cmath>

namespace lpg::io {

namespace {

void appendField(std::string& out, double v) {
    if (std::isfinite(v))
        appendCsvNumber(out, v, '.');
}

std::string curveCsv(const char* first, const var::Curve& c) {
    std::string out = std::string(first) + ",p5_kW,p50_kW,p95_kW\r\n";
    for (std::size_t j = 0; j < c.x.size() && j < c.p50.size(); ++j) {
        appendField(out, c.x[j]);
        for (const auto* col : {&c.p5, &c.p50, &c.p95}) {
            out += ',';
            appendField(out, (*col)[j]);
        }
        out += "\r\n";
    }
    return out;
}

} // namespace

std::string ensembleTableCsv(const var::Ensemble& e) {
    std::string out = "variant";
    for (const std::string& k : e.keys)
        out += "," + k;
    out += ",error\r\n";
    for (const var::Record& r : e.records) {
        out += std::to_string(r.variant);
        for (std::size_t k = 0; k < e.keys.size(); ++k) {
            out += ',';
            if (k < r.values.size())
                appendField(out, r.values[k]);
        }
        out += ',';
        appendCsvText(out, r.error, ',');
        out += "\r\n";
    }
    return out;
}

std::string ensembleLdcCsv(const var::Ensemble& e) {
    return curveCsv("fraction", var::ensembleLdc(e));
}

std::string ensembleBandsCsv(const var::Ensemble& e) {
    return curveCsv("t_start_s", var::ensembleBands(e));
}

} // namespace lpg::io
