#include "powertrain/powertrainjson.h"

#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"

#include <set>

namespace lpg::pt {

namespace {

//! Keys that take "auto" (0 inside).
bool autoKey(std::string_view key) {
    return key == "battery.E_nom_kWh" || key == "fuel_cell.P_r_kW";
}

void error(Messages& out, const std::string& context, const std::string& key,
           const std::string& text, const char* code) {
    out.add({Severity::Error,
             substitute(translate("Powertrain", "%1: %2"),
                        {key.empty() ? context : context + " \"" + key + "\"", text}),
             -1, context + (key.empty() ? "" : "." + key), std::nullopt, code});
}

std::vector<std::string_view> allKeys() {
    std::vector<std::string_view> keys = {"id", "ideal", "preset", "note"};
    for (const PowertrainParam& p : powertrainParams())
        keys.push_back(p.spec.key);
    return keys;
}

void readMembers(const json::Value& obj, const std::string& prefix, PowertrainConfig& c,
                 Messages& out, const std::string& context, bool& ok) {
    for (const auto& [name, v] : obj.toObject()) {
        const std::string key = prefix.empty() ? name : prefix + "." + name;
        if (prefix.empty() && (name == "preset" || name == "note"))
            continue;
        if (prefix.empty() && name == "id") {
            if (!v.isString() || v.toString().empty()) {
                error(out, context, key, translate("Powertrain", "must be a non-empty string"),
                      "powertrain.type");
                ok = false;
            } else {
                c.id = v.toString();
            }
            continue;
        }
        if (prefix.empty() && name == "ideal") {
            if (!v.isBool()) {
                error(out, context, key, translate("Powertrain", "must be true or false"),
                      "powertrain.type");
                ok = false;
            } else {
                c.ideal = v.toBool();
            }
            continue;
        }
        const int i = findPowertrainParam(key);
        if (i < 0) {
            bool group = false; // a group of keys ("engine": {...})
            for (const PowertrainParam& p : powertrainParams())
                group = group || p.spec.key.rfind(key + ".", 0) == 0;
            if (group && v.isObject()) {
                readMembers(v, key, c, out, context, ok);
                continue;
            }
            if (group) {
                error(out, context, key,
                      substitute(translate("Powertrain", "must be an object {…}, got %1"),
                                 {json::typeName(v.type())}),
                      "powertrain.type");
                ok = false;
                continue;
            }
            error(out, context, key,
                  translate("Powertrain", "unknown key") + didYouMean(key, allKeys()),
                  "powertrain.unknown_key");
            ok = false;
            continue;
        }
        const PowertrainParam& p = powertrainParams()[static_cast<std::size_t>(i)];
        const ParamSpec& s = p.spec;
        if (s.type == ParamType::Choice) {
            if (!v.isString() || !p.setChoice(c, v.toString())) {
                std::string list;
                for (std::string_view ch : s.choices)
                    list += (list.empty() ? "" : ", ") + std::string(ch);
                error(out, context, key,
                      substitute(translate("Powertrain", "must be one of %1, got %2"),
                                 {list, v.isString() ? "\"" + v.toString() + "\""
                                                     : json::typeName(v.type())}),
                      "powertrain.choice");
                ok = false;
            }
            continue;
        }
        if (v.isString() && v.toString() == "auto" && autoKey(key)) {
            *p.number(c) = 0;
            continue;
        }
        if (!v.isNumber()) {
            error(
                out, context, key,
                substitute(translate("Powertrain", "must be a number [%1], got %2"),
                           {std::string(s.unit.empty() ? "-" : s.unit), json::typeName(v.type())}) +
                    (autoKey(key) ? translate("Powertrain", " (or \"auto\")") : std::string()),
                "powertrain.type");
            ok = false;
            continue;
        }
        const double x = v.toNumber();
        if (!s.accepts(x) && !(autoKey(key) && x == 0)) {
            error(out, context, key,
                  s.unit.empty()
                      ? substitute(translate("Powertrain", "must be in %1, got %2"),
                                   {s.rangeText(), formatNumber(x)})
                      : substitute(translate("Powertrain", "must be in %1 %2, got %3"),
                                   {s.rangeText(), std::string(s.unit), formatNumber(x)}),
                  "powertrain.range");
            ok = false;
            continue;
        }
        *p.number(c) = x;
    }
}

json::Value numberOrAuto(std::string_view key, double x) {
    if (autoKey(key) && x == 0)
        return json::Value("auto");
    return json::Value(x);
}

} // namespace

bool readPowertrain(const json::Value& value, PowertrainConfig& c, Messages& out,
                    const std::string& context) {
    if (!value.isObject()) {
        error(out, context, {},
              substitute(translate("Powertrain", "must be an object, got %1"),
                         {json::typeName(value.type())}),
              "powertrain.type");
        return false;
    }
    bool ok = true;
    readMembers(value, {}, c, out, context, ok);
    return ok;
}

json::Value powertrainToJson(const PowertrainConfig& cfg) {
    PowertrainConfig c = cfg;
    json::Value v{json::Object{}};
    v.set("id", json::Value(c.id));
    for (const PowertrainParam& p : powertrainParams()) {
        const std::string key(p.spec.key);
        const json::Value x = p.spec.type == ParamType::Choice ? json::Value(p.getChoice(c))
                                                               : numberOrAuto(key, *p.number(c));
        // Nest by the dotted path.
        json::Value* at = &v;
        std::size_t start = 0;
        for (std::size_t dot = key.find('.'); dot != std::string::npos;
             start = dot + 1, dot = key.find('.', start)) {
            const std::string part = key.substr(start, dot - start);
            if (!at->find(part))
                at->set(part, json::Value(json::Object{}));
            at = at->find(part);
        }
        at->set(key.substr(start), x);
    }
    if (c.ideal)
        v.set("ideal", json::Value(true));
    return v;
}

std::string defaultPresetId(std::string_view machineType) {
    return std::string(machineType) + "_default";
}

std::vector<PowertrainConfig> planVariants(const json::Value* powertrain,
                                           const json::Value* compare, std::string_view machineType,
                                           const PowertrainDefaults& defaults, Messages& out) {
    const std::size_t errorsBefore = out.count(Severity::Error);
    std::string presetId = defaultPresetId(machineType);
    if (powertrain && powertrain->isObject())
        if (const json::Value* p = powertrain->find("preset"); p) {
            if (!p->isString())
                error(out, "powertrain", "preset",
                      translate("Powertrain", "must be the id of a powertrain preset"),
                      "powertrain.type");
            else
                presetId = p->toString();
        }
    const auto it = defaults.find(presetId);
    if (it == defaults.end()) {
        std::vector<std::string_view> ids;
        for (const auto& [id, v] : defaults)
            ids.push_back(id);
        error(out, "powertrain", "preset",
              substitute(translate("Powertrain", "no powertrain preset \"%1\"%2"),
                         {presetId, didYouMean(presetId, ids)}),
              "powertrain.preset");
        return {};
    }
    PowertrainConfig base;
    readPowertrain(it->second, base, out, presetId);
    if (powertrain)
        readPowertrain(*powertrain, base, out, "powertrain");
    std::vector<PowertrainConfig> variants;
    if (!compare) {
        if (!powertrain || !powertrain->find("id"))
            base.id = "default";
        variants.push_back(base);
    } else if (!compare->isArray() || compare->toArray().empty()) {
        error(out, "compare", {},
              translate("Powertrain", "must be a list of variant objects {\"id\": …}"),
              "powertrain.type");
    } else {
        std::set<std::string> ids;
        const json::Array& list = compare->toArray();
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string context = "compare[" + std::to_string(i + 1) + "]";
            PowertrainConfig c = base;
            c.id = "variant_" + std::to_string(i + 1);
            if (!list[i].isObject() || !list[i].find("id"))
                error(out, context, "id", translate("Powertrain", "every variant needs an \"id\""),
                      "powertrain.missing");
            readPowertrain(list[i], c, out, context);
            if (!ids.insert(c.id).second)
                error(out, context, "id",
                      substitute(translate("Powertrain", "the variant id \"%1\" is used twice"),
                                 {c.id}),
                      "powertrain.duplicate");
            variants.push_back(c);
        }
    }
    if (out.count(Severity::Error) > errorsBefore)
        return {};
    return variants;
}

bool variantFromWords(std::string_view words, std::string_view machineType,
                      const PowertrainDefaults& defaults, PowertrainConfig& out, Messages& msgs) {
    const std::size_t colon = words.find(':');
    Supply s;
    Drive d;
    if (colon == std::string_view::npos || !parseSupply(words.substr(0, colon), s) ||
        !parseDrive(words.substr(colon + 1), d)) {
        std::string supplies, drives;
        for (Supply x : allSupplies())
            supplies += (supplies.empty() ? "" : ", ") + std::string(supplyName(x));
        for (Drive x : allDrives())
            drives += (drives.empty() ? "" : ", ") + std::string(driveName(x));
        msgs.add({Severity::Error,
                  substitute(translate("Powertrain", "--powertrain \"%1\": give SUPPLY:DRIVE "
                                                     "with SUPPLY one of %2 and DRIVE one of %3, "
                                                     "a variant file, or none"),
                             {std::string(words), supplies, drives}),
                  -1, "powertrain", std::nullopt, "powertrain.choice"});
        return false;
    }
    const auto it = defaults.find(defaultPresetId(machineType));
    PowertrainConfig c;
    if (it != defaults.end())
        readPowertrain(it->second, c, msgs, it->first);
    c.supply = s;
    c.drive = d;
    c.id = std::string(words);
    out = c;
    return true;
}

void checkPowertrain(const PowertrainConfig& c, std::span<const ActuatorPort> ports, Messages& out,
                     const std::string& context) {
    if (c.supply == Supply::ElectroHydraulic && isEngineDrive(c.drive))
        error(out, context, "supply",
              substitute(translate("Powertrain", "electro_hydraulic needs a DC bus: use the "
                                                 "drive diesel_electric, battery, grid or "
                                                 "fuel_cell, not %1"),
                         {std::string(driveName(c.drive))}),
              "powertrain.combination");
    for (const ActuatorPort& p : ports)
        if (p.kind == ActuatorKind::Rotary && !(p.D_eff > 0))
            error(out, context, "supply",
                  substitute(translate("Powertrain",
                                       "the %1 motor has no displacement: set the machine's "
                                       "swing motor displacement (m³/rad) to supply it"),
                             {p.id}),
                  "powertrain.displacement");
    if (c.engine.n_idle_rpm >= c.engine.n_r_rpm)
        error(out, context, "engine.n_idle_rpm",
              substitute(translate("Powertrain", "low idle %1 rpm must be below the rated "
                                                 "speed %2 rpm"),
                         {formatNumber(c.engine.n_idle_rpm), formatNumber(c.engine.n_r_rpm)}),
              "powertrain.range");
    if (c.engine.speed == EngineSpeed::Constant && c.engine.n_work_rpm > 1.07 * c.engine.n_r_rpm)
        error(
            out, context, "engine.n_work_rpm",
            substitute(translate("Powertrain", "working speed %1 rpm is above the engine's "
                                               "high idle %2 rpm"),
                       {formatNumber(c.engine.n_work_rpm), formatNumber(1.07 * c.engine.n_r_rpm)}),
            "powertrain.range");
}

} // namespace lpg::pt
