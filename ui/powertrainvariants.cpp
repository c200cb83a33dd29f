#include "powertrainvariants.h"

#include "plandocument.h"

#include "machines/machine.h"

#include <algorithm>

namespace lpg::ui {

namespace {

using pt::PowertrainConfig;
using pt::PowertrainParam;

std::vector<std::string> splitKey(std::string_view key) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t dot = key.find('.'); dot != std::string_view::npos;
         start = dot + 1, dot = key.find('.', start))
        parts.emplace_back(key.substr(start, dot - start));
    parts.emplace_back(key.substr(start));
    return parts;
}

//! Sets the member at a dotted path, creating the objects on the way.
void setPath(json::Value& object, std::string_view key, json::Value value) {
    const std::vector<std::string> parts = splitKey(key);
    json::Value* at = &object;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        json::Value* next = at->find(parts[i]);
        if (!next || !next->isObject()) {
            at->set(parts[i], json::Value(json::Object{}));
            next = at->find(parts[i]);
        }
        at = next;
    }
    at->set(parts.back(), std::move(value));
}

const json::Value* findPath(const json::Value& object, std::string_view key) {
    const json::Value* at = &object;
    for (const std::string& part : splitKey(key)) {
        if (!at->isObject())
            return nullptr;
        at = at->find(part);
        if (!at)
            return nullptr;
    }
    return at;
}

//! Removes the member at a dotted path and the objects it leaves empty.
void removePath(json::Value& object, std::string_view key) {
    const std::vector<std::string> parts = splitKey(key);
    std::vector<json::Value*> chain = {&object};
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        json::Value* next = chain.back()->find(parts[i]);
        if (!next || !next->isObject())
            return;
        chain.push_back(next);
    }
    chain.back()->remove(parts.back());
    for (std::size_t i = chain.size() - 1; i > 0; --i) {
        if (!chain[i]->toObject().empty())
            break;
        chain[i - 1]->remove(parts[i - 1]);
    }
}

//! Sets "id" as the first member (where a reader looks for it).
void setId(json::Value& object, const std::string& id) {
    if (json::Value* v = object.find("id")) {
        *v = json::Value(id);
        return;
    }
    json::Object& members = object.toObject();
    members.insert(members.begin(), json::Member("id", json::Value(id)));
}

//! `base` with the keys of `overrides` (errors cannot occur for keys that resolved before).
PowertrainConfig overlay(PowertrainConfig base, const json::Value& overrides) {
    if (overrides.isObject()) {
        Messages ignored;
        pt::readPowertrain(overrides, base, ignored, "powertrain");
    }
    return base;
}

} // namespace

PowertrainVariants::PowertrainVariants(Keys keys, std::string machineType,
                                       const pt::PowertrainDefaults& defaults)
    : keys_(std::move(keys))
    , machineType_(std::move(machineType))
    , defaults_(&defaults) {
    referenceId_ = pt::defaultPresetId(machineType_);
    if (keys_.powertrain.isObject())
        if (const json::Value* p = keys_.powertrain.find("preset"); p && p->isString())
            referenceId_ = p->toString();
    if (const auto it = defaults.find(referenceId_); it != defaults.end()) {
        Messages ignored; // a broken preset shows in messages() below
        pt::readPowertrain(it->second, reference_, ignored, referenceId_);
    }
    if (!hasPowertrain() || machineType_.empty())
        return;
    variants_ = pt::planVariants(keys_.powertrain.isNull() ? nullptr : &keys_.powertrain,
                                 keys_.compare.isNull() ? nullptr : &keys_.compare, machineType_,
                                 defaults, messages_);
    ok_ = !messages_.hasErrors() && !variants_.empty();
    if (!ok_)
        variants_.clear();
}

PowertrainVariants PowertrainVariants::of(const PlanDocument& document) {
    const Machine* m = document.machine();
    return PowertrainVariants({document.plan().powertrain, document.plan().compare},
                              m ? std::string(m->type().id) : std::string(),
                              document.powertrainDefaults());
}

int PowertrainVariants::indexOf(std::string_view id) const {
    for (int i = 0; i < count(); ++i)
        if (variant(i).id == id)
            return i;
    return -1;
}

bool PowertrainVariants::isAutoKey(std::string_view key) {
    return key == "battery.E_nom_kWh" || key == "fuel_cell.P_r_kW";
}

json::Value PowertrainVariants::paramValue(const PowertrainParam& p, const PowertrainConfig& c) {
    if (p.spec.type == ParamType::Choice)
        return json::Value(p.getChoice(c));
    PowertrainConfig copy = c;
    const double x = *p.number(copy);
    if (x == 0 && isAutoKey(p.spec.key))
        return json::Value("auto");
    return json::Value(x);
}

bool PowertrainVariants::setParamValue(const PowertrainParam& p, PowertrainConfig& c,
                                       const json::Value& value) {
    if (p.spec.type == ParamType::Choice)
        return value.isString() && p.setChoice(c, value.toString());
    const bool autoKey = isAutoKey(p.spec.key);
    if (autoKey && value.isString() && value.toString() == "auto") {
        *p.number(c) = 0;
        return true;
    }
    if (!value.isNumber())
        return false;
    const double x = value.toNumber();
    if (!p.spec.accepts(x) && !(autoKey && x == 0))
        return false;
    *p.number(c) = x;
    return true;
}

bool PowertrainVariants::isChanged(int i, int param) const {
    const PowertrainParam& p = pt::powertrainParams()[static_cast<std::size_t>(param)];
    return !(paramValue(p, variant(i)) == paramValue(p, reference_));
}

int PowertrainVariants::changedCount(int i) const {
    int n = 0;
    for (int p = 0; p < static_cast<int>(pt::powertrainParams().size()); ++p)
        n += isChanged(i, p);
    return n;
}

PowertrainConfig PowertrainVariants::layerBelow() const {
    return isComparison() ? overlay(reference_, keys_.powertrain) : reference_;
}

void PowertrainVariants::prune(json::Value& overrides, const PowertrainConfig& below) {
    for (const PowertrainParam& p : pt::powertrainParams()) {
        const json::Value* v = findPath(overrides, p.spec.key);
        if (!v)
            continue;
        PowertrainConfig c = below;
        if (setParamValue(p, c, *v) && paramValue(p, c) == paramValue(p, below))
            removePath(overrides, p.spec.key);
    }
}

PowertrainVariants::Keys PowertrainVariants::defaultPowertrain() {
    return {json::Value(json::Object{}), json::Value()};
}

PowertrainVariants::Keys PowertrainVariants::withParameter(int i, int param,
                                                           const json::Value& value) const {
    if (!ok_ || i < 0 || i >= count() || param < 0 ||
        param >= static_cast<int>(pt::powertrainParams().size()))
        return keys_;
    const PowertrainParam& p = pt::powertrainParams()[static_cast<std::size_t>(param)];
    const PowertrainConfig below = layerBelow();
    PowertrainConfig edited = below;
    if (!setParamValue(p, edited, value))
        return keys_;
    Keys k = keys_;
    json::Value& target =
        isComparison() ? k.compare.toArray()[static_cast<std::size_t>(i)] : k.powertrain;
    const json::Value v = paramValue(p, edited);
    if (v == paramValue(p, below))
        removePath(target, p.spec.key);
    else
        setPath(target, p.spec.key, v);
    return k;
}

PowertrainVariants::Keys PowertrainVariants::withVariantAdded(const std::string& id,
                                                              pt::Supply supply,
                                                              pt::Drive drive) const {
    if (!ok_)
        return keys_;
    Keys k = keys_;
    if (!isComparison()) {
        // The single variant becomes the first (the reference of the savings); "powertrain"
        // stays the layer both share.
        const std::string first = variant(0).id;
        k.powertrain.remove("id");
        k.compare = json::Value(json::Array{json::Value(json::Object{{"id", json::Value(first)}})});
    }
    const PowertrainConfig below = overlay(reference_, k.powertrain);
    json::Value entry{json::Object{{"id", json::Value(id)}}};
    if (supply != below.supply)
        entry.set("supply", json::Value(std::string(pt::supplyName(supply))));
    if (drive != below.drive)
        entry.set("drive", json::Value(std::string(pt::driveName(drive))));
    k.compare.toArray().push_back(std::move(entry));
    return k;
}

PowertrainVariants::Keys PowertrainVariants::withVariantDuplicated(int i,
                                                                   const std::string& id) const {
    if (!ok_ || i < 0 || i >= count())
        return keys_;
    Keys k = keys_;
    if (!isComparison()) {
        const std::string first = variant(0).id;
        k.powertrain.remove("id");
        k.compare = json::Value(json::Array{json::Value(json::Object{{"id", json::Value(first)}}),
                                            json::Value(json::Object{{"id", json::Value(id)}})});
        return k;
    }
    json::Array& list = k.compare.toArray();
    json::Value copy = list[static_cast<std::size_t>(i)];
    setId(copy, id);
    list.insert(list.begin() + i + 1, std::move(copy));
    return k;
}

PowertrainVariants::Keys PowertrainVariants::withVariantRenamed(int i,
                                                                const std::string& id) const {
    if (!ok_ || i < 0 || i >= count())
        return keys_;
    Keys k = keys_;
    if (isComparison()) {
        setId(k.compare.toArray()[static_cast<std::size_t>(i)], id);
    } else if (id == "default") {
        k.powertrain.remove("id"); // the one variant's implicit id
    } else {
        setId(k.powertrain, id);
    }
    return k;
}

PowertrainVariants::Keys PowertrainVariants::withVariantRemoved(int i) const {
    if (!ok_ || !isComparison() || i < 0 || i >= count() || count() < 2)
        return keys_;
    Keys k = keys_;
    json::Array& list = k.compare.toArray();
    list.erase(list.begin() + i);
    if (list.size() > 1)
        return k;
    // One left: back to a single "powertrain" with its keys.
    json::Value last = list.front();
    json::Value single = k.powertrain.isObject() ? k.powertrain : json::Value(json::Object{});
    const json::Value* idValue = last.find("id");
    const std::string id = idValue && idValue->isString() ? idValue->toString() : std::string();
    last.remove("id");
    json::deepMerge(single, last);
    prune(single, reference_);
    if (!id.empty() && id != "default")
        setId(single, id);
    k.powertrain = std::move(single);
    k.compare = json::Value();
    return k;
}

QString PowertrainVariants::idProblem(int i, const QString& id) const {
    const QString trimmed = id.trimmed();
    if (trimmed.isEmpty())
        return tr("A variant needs a name.");
    if (trimmed != id)
        return tr("A variant name cannot start or end with a space.");
    const int other = indexOf(id.toStdString());
    if (other >= 0 && other != i)
        return tr("There is already a variant named “%1”: every variant needs a name of its "
                  "own.")
            .arg(id);
    return {};
}

std::string PowertrainVariants::uniqueId(const std::string& base) const {
    if (indexOf(base) < 0)
        return base;
    for (int n = 2;; ++n) {
        const std::string id = base + "_" + std::to_string(n);
        if (indexOf(id) < 0)
            return id;
    }
}

} // namespace lpg::ui
