#include "measure/logmap.h"

#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace lpg::meas {

namespace {

void error(Messages& m, const std::string& key, const std::string& text, const char* code) {
    m.add({Severity::Error, key + ": " + text, -1, key, std::nullopt, code});
}

struct UnitRow {
    std::string_view name, dimension;
    double to_si;
};

constexpr double kDeg = std::numbers::pi / 180;

constexpr std::array<UnitRow, 33> kUnits = {{
    {"bar", "pressure", 1e5},
    {"MPa", "pressure", 1e6},
    {"kPa", "pressure", 1e3},
    {"Pa", "pressure", 1},
    {"psi", "pressure", 6894.757293168361},
    {"deg", "angle", kDeg},
    {"°", "angle", kDeg},
    {"rad", "angle", 1},
    {"m", "length", 1},
    {"mm", "length", 1e-3},
    {"cm", "length", 1e-2},
    {"m/s", "speed", 1},
    {"mm/s", "speed", 1e-3},
    {"km/h", "speed", 1 / 3.6},
    {"deg/s", "angular rate", kDeg},
    {"°/s", "angular rate", kDeg},
    {"rad/s", "angular rate", 1},
    {"rpm", "angular rate", 2 * std::numbers::pi / 60},
    {"deg/s²", "angular acceleration", kDeg},
    {"rad/s²", "angular acceleration", 1},
    {"m/s²", "acceleration", 1},
    {"kN", "force", 1e3},
    {"N", "force", 1},
    {"kNm", "torque", 1e3},
    {"Nm", "torque", 1},
    {"kW", "power", 1e3},
    {"W", "power", 1},
    {"l/min", "flow", 1e-3 / 60},
    {"m³/s", "flow", 1},
    {"kg", "mass", 1},
    {"t", "mass", 1e3},
    {"kWh", "energy", 3.6e6},
    {"kg m²", "inertia", 1},
}};

//! Unit names as logs spell them: "kN·m", "kN m", "N·m", "deg/s^2", "l/min" …
std::string normalised(std::string_view u) {
    std::string s(u);
    const auto replace = [&s](std::string_view a, std::string_view b) {
        for (std::size_t p = s.find(a); p != std::string::npos; p = s.find(a, p + b.size()))
            s.replace(p, a.size(), b);
    };
    replace("kN·m", "kNm");
    replace("kN m", "kNm");
    replace("N·m", "Nm");
    replace("N m", "Nm");
    replace("^2", "²");
    replace("s2", "s²");
    replace("L/min", "l/min");
    replace("kg·m²", "kg m²");
    replace("kgm2", "kg m²");
    return s;
}

} // namespace

std::optional<Unit> findUnit(std::string_view name) {
    const std::string n = normalised(name);
    for (const UnitRow& u : kUnits)
        if (u.name == n)
            return Unit{u.dimension, u.to_si};
    return std::nullopt;
}

LogMap logMapFromJson(const json::Value& doc, Messages& m) {
    LogMap map;
    if (!doc.isObject()) {
        error(m, "mapping", translate("Measurements", "must be a JSON object"), "logmap.type");
        return map;
    }
    const std::vector<std::string_view> top = {"format", "version",  "delimiter", "decimal",
                                               "time",   "channels", "note"};
    for (const auto& [key, v] : doc.toObject())
        if (std::find(top.begin(), top.end(), key) == top.end())
            error(m, key,
                  substitute(translate("Measurements", "unknown key%1"), {didYouMean(key, top)}),
                  "logmap.key");
    const json::Value* format = doc.find("format");
    if (!format || !format->isString() || format->toString() != kMapFormat)
        error(m, "format", translate("Measurements", "must be \"lpg-log-map\""), "logmap.format");
    const json::Value* version = doc.find("version");
    if (!version || !version->isNumber() || version->toNumber() != 1)
        error(m, "version", translate("Measurements", "must be 1"), "logmap.version");
    if (const json::Value* d = doc.find("delimiter")) {
        const std::string s = d->isString() ? d->toString() : std::string("?");
        if (s == "auto")
            map.delimiter = 0;
        else if (s == "," || s == ";")
            map.delimiter = s[0];
        else if (s == "\t" || s == "tab")
            map.delimiter = '\t';
        else
            error(m, "delimiter",
                  substitute(translate("Measurements",
                                       "must be \"auto\", \",\", \";\" or \"tab\", got %1"),
                             {json::describe(*d)}),
                  "logmap.delimiter");
    }
    if (const json::Value* d = doc.find("decimal")) {
        const std::string s = d->isString() ? d->toString() : std::string("?");
        if (s == "auto")
            map.decimal = 0;
        else if (s == "." || s == ",")
            map.decimal = s[0];
        else
            error(m, "decimal",
                  substitute(translate("Measurements", "must be \"auto\", \".\" or \",\", got %1"),
                             {json::describe(*d)}),
                  "logmap.decimal");
    }
    const json::Value* time = doc.find("time");
    if (!time || !time->isObject()) {
        error(m, "time",
              translate("Measurements", "must be an object {\"column\": …, \"unit\": \"s\"}"),
              "logmap.time");
    } else {
        for (const auto& [key, v] : time->toObject())
            if (key != "column" && key != "unit")
                error(m, "time." + key,
                      substitute(translate("Measurements", "unknown key%1"),
                                 {didYouMean(key, {"column", "unit"})}),
                      "logmap.key");
        const json::Value* c = time->find("column");
        if (!c || !c->isString() || c->toString().empty())
            error(m, "time.column", translate("Measurements", "must name the time column"),
                  "logmap.time");
        else
            map.time_column = c->toString();
        if (const json::Value* u = time->find("unit")) {
            const std::string s = u->isString() ? u->toString() : std::string();
            if (s == "s")
                map.time_unit = TimeUnit::Seconds;
            else if (s == "ms")
                map.time_unit = TimeUnit::Milliseconds;
            else if (s == "iso8601")
                map.time_unit = TimeUnit::Iso8601;
            else
                error(m, "time.unit",
                      substitute(
                          translate("Measurements", "must be \"s\", \"ms\" or \"iso8601\", got %1"),
                          {json::describe(*u)}),
                      "logmap.unit");
        }
    }
    const json::Value* channels = doc.find("channels");
    if (!channels || !channels->isObject() || channels->toObject().empty()) {
        error(m, "channels",
              translate("Measurements", "must be a non-empty object {\"<LPG channel>\": "
                                        "{\"column\": …, \"unit\": …}}"),
              "logmap.channels");
        return map;
    }
    for (const auto& [key, v] : channels->toObject()) {
        const std::string base = "channels." + key;
        if (!v.isObject()) {
            error(m, base, translate("Measurements", "must be an object"), "logmap.type");
            continue;
        }
        MappedChannel ch;
        ch.channel = key;
        for (const auto& [k, x] : v.toObject())
            if (k != "column" && k != "unit" && k != "scale" && k != "offset")
                error(m, base + "." + k,
                      substitute(translate("Measurements", "unknown key%1"),
                                 {didYouMean(k, {"column", "unit", "scale", "offset"})}),
                      "logmap.key");
        const json::Value* c = v.find("column");
        if (!c || !c->isString() || c->toString().empty())
            error(m, base + ".column", translate("Measurements", "must name a log column"),
                  "logmap.column");
        else
            ch.column = c->toString();
        const json::Value* u = v.find("unit");
        const json::Value* sc = v.find("scale");
        const json::Value* of = v.find("offset");
        if (u && (sc || of))
            error(m, base,
                  translate("Measurements", "give either \"unit\" or \"scale\"/\"offset\""),
                  "logmap.unit");
        if (u) {
            if (!u->isString() || !findUnit(u->toString()))
                error(
                    m, base + ".unit",
                    substitute(translate("Measurements", "unknown unit %1"), {json::describe(*u)}),
                    "logmap.unit");
            else
                ch.unit = u->toString();
        }
        for (auto [value, target, name] :
             {std::tuple{sc, &ch.scale, "scale"}, std::tuple{of, &ch.offset, "offset"}}) {
            if (!value)
                continue;
            if (!value->isNumber() || !std::isfinite(value->toNumber()))
                error(m, base + "." + name,
                      substitute(translate("Measurements", "must be a number, got %1"),
                                 {json::describe(*value)}),
                      "logmap.type");
            else
                *target = value->toNumber();
        }
        map.channels.push_back(std::move(ch));
    }
    return map;
}

json::Value logMapToJson(const LogMap& map) {
    json::Value o{json::Object{}};
    o.set("format", std::string(kMapFormat));
    o.set("version", 1);
    o.set("delimiter", map.delimiter == 0      ? "auto"
                       : map.delimiter == '\t' ? "tab"
                                               : std::string(1, map.delimiter));
    o.set("decimal", map.decimal == 0 ? "auto" : std::string(1, map.decimal));
    json::Value t{json::Object{}};
    t.set("column", map.time_column);
    t.set("unit", map.time_unit == TimeUnit::Seconds        ? "s"
                  : map.time_unit == TimeUnit::Milliseconds ? "ms"
                                                            : "iso8601");
    o.set("time", std::move(t));
    json::Value ch{json::Object{}};
    for (const MappedChannel& c : map.channels) {
        json::Value v{json::Object{}};
        v.set("column", c.column);
        if (!c.unit.empty()) {
            v.set("unit", c.unit);
        } else {
            v.set("scale", c.scale);
            v.set("offset", c.offset);
        }
        ch.set(c.channel, std::move(v));
    }
    o.set("channels", std::move(ch));
    return o;
}

void resolveUnits(LogMap& map,
                  const std::function<std::optional<std::string>(const std::string&)>& channelUnit,
                  Messages& m) {
    for (MappedChannel& c : map.channels) {
        const std::string key = "channels." + c.channel;
        const std::optional<std::string> target = channelUnit(c.channel);
        if (!target) {
            error(m, key,
                  translate("Measurements",
                            "is not a channel of this machine (the keys are LPG's CSV column "
                            "names, e.g. boom_angle_deg)"),
                  "logmap.channel");
            continue;
        }
        if (c.unit.empty())
            continue;
        const std::optional<Unit> from = findUnit(c.unit);
        const std::optional<Unit> to = findUnit(*target);
        if (!from || !to || from->dimension != to->dimension) {
            error(m, key + ".unit",
                  substitute(
                      translate("Measurements", "%1 does not fit the channel, whose unit is %2"),
                      {c.unit, *target}),
                  "logmap.unit");
            continue;
        }
        c.scale = from->to_si / to->to_si;
        c.offset = 0;
    }
}

} // namespace lpg::meas
