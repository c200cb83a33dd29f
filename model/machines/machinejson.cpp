#include "machinejson.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace lpg {

namespace {

const json::Value* getPath(const json::Value& root, std::string_view dotted) {
    const json::Value* cur = &root;
    while (cur) {
        const auto dot = dotted.find('.');
        cur = cur->find(dotted.substr(0, dot));
        if (dot == std::string_view::npos)
            return cur;
        dotted.remove_prefix(dot + 1);
    }
    return nullptr;
}

void setPath(json::Value& root, std::string_view dotted, json::Value v) {
    json::Value* cur = &root;
    while (true) {
        const auto dot = dotted.find('.');
        const std::string_view head = dotted.substr(0, dot);
        if (dot == std::string_view::npos) {
            cur->set(head, std::move(v));
            return;
        }
        json::Value* next = cur->find(head);
        if (!next || !next->isObject()) {
            cur->set(head, json::Value(json::Object{}));
            next = cur->find(head);
        }
        cur = next;
        dotted.remove_prefix(dot + 1);
    }
}

constexpr std::string_view kBoxKeys[] = {"name", "mass", "length", "width", "d"};

json::Value boxesToJson(const std::vector<Box>& boxes) {
    json::Array arr;
    for (const Box& b : boxes) {
        json::Value o{json::Object{}};
        o.set("name", json::Value(b.name));
        o.set("mass", json::Value(b.mass));
        o.set("length", json::Value(b.length));
        o.set("width", json::Value(b.width));
        o.set("d", json::Value(b.d));
        arr.push_back(std::move(o));
    }
    return json::Value(std::move(arr));
}

struct Reader {
    Messages& messages;
    const std::string& context;

    void error(const std::string& field, const std::string& text,
               const char* code = "machine.json") {
        messages.add({Severity::Error, context + ": " + text, -1, context + "." + field,
                      std::nullopt, code});
    }

    void wrongType(const std::string& key, std::string_view expected, const json::Value& got) {
        error(key,
              substitute(translate("Machine", "\"%1\" must be %2, got %3"),
                         {key, expected, json::typeName(got.type())}),
              "machine.type");
    }

    std::optional<std::vector<Box>> readBoxes(const std::string& key, const json::Value& v) {
        if (!v.isArray()) {
            wrongType(key, translate("Machine", "a list of blocks"), v);
            return std::nullopt;
        }
        std::vector<Box> out;
        bool ok = true;
        for (std::size_t i = 0; i < v.toArray().size(); ++i) {
            const json::Value& e = v.toArray()[i];
            const std::string where = key + "[" + std::to_string(i + 1) + "]";
            if (!e.isObject()) {
                wrongType(where, translate("Machine", "an object"), e);
                ok = false;
                continue;
            }
            Box b;
            for (const auto& [k, val] : e.toObject()) {
                if (std::find(std::begin(kBoxKeys), std::end(kBoxKeys), k) == std::end(kBoxKeys)) {
                    error(where + "." + k,
                          substitute(translate("Machine", "unknown key \"%1\" in %2%3"),
                                     {k, where,
                                      didYouMean(k, {std::begin(kBoxKeys), std::end(kBoxKeys)})}),
                          "machine.unknown");
                    ok = false;
                }
            }
            for (std::string_view k : kBoxKeys) {
                const json::Value* m = e.find(k);
                const std::string field = where + "." + std::string(k);
                if (!m) {
                    if (k == "name")
                        continue;
                    error(field, substitute(translate("Machine", "missing \"%1\""), {field}),
                          "machine.missing");
                    ok = false;
                    continue;
                }
                if (k == "name") {
                    if (!m->isString()) {
                        wrongType(field, translate("Machine", "a string"), *m);
                        ok = false;
                    } else {
                        b.name = m->toString();
                    }
                    continue;
                }
                if (!m->isNumber()) {
                    wrongType(field, translate("Machine", "a number"), *m);
                    ok = false;
                    continue;
                }
                const double x = m->toNumber();
                if (k == "mass")
                    b.mass = x;
                else if (k == "length")
                    b.length = x;
                else if (k == "width")
                    b.width = x;
                else
                    b.d = x;
            }
            out.push_back(std::move(b));
        }
        if (!ok)
            return std::nullopt;
        return out;
    }

    //! Reports every key of `obj` (at `prefix`) that no parameter uses.
    void unknownKeys(const json::Value& obj, const std::string& prefix,
                     const std::vector<std::string>& known, const std::set<std::string>& groups) {
        for (const auto& [k, v] : obj.toObject()) {
            const std::string path = prefix.empty() ? k : prefix + "." + k;
            if (prefix.empty() &&
                (k == "type" || k == "id" || k == "name" || k == "format" || k == "version"))
                continue;
            if (std::find(known.begin(), known.end(), path) != known.end())
                continue;
            if (groups.count(path)) {
                if (v.isObject())
                    unknownKeys(v, path, known, groups);
                else
                    wrongType(path, translate("Machine", "an object"), v);
                continue;
            }
            std::vector<std::string_view> candidates(known.begin(), known.end());
            error(path,
                  substitute(translate("Machine", "unknown parameter \"%1\"%2"),
                             {path, didYouMean(path, candidates)}),
                  "machine.unknown");
        }
    }
};

} // namespace

json::Value machineToJson(const Machine& m) {
    json::Value out{json::Object{}};
    out.set("type", json::Value(std::string(m.type().id)));
    out.set("id", json::Value(m.id));
    out.set("name", json::Value(m.name));
    const auto specs = m.parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        switch (specs[i].type) {
        case ParamType::Number:
            setPath(out, specs[i].key, json::Value(m.number(i)));
            break;
        case ParamType::Choice:
            setPath(out, specs[i].key, json::Value(m.choice(i)));
            break;
        case ParamType::Boxes:
            setPath(out, specs[i].key, boxesToJson(m.boxes(i)));
            break;
        }
    }
    return out;
}

std::unique_ptr<Machine> machineFromJson(const json::Value& value, Messages& messages,
                                         const std::string& context) {
    Reader r{messages, context};
    const std::size_t errorsBefore = messages.count(Severity::Error);
    if (!value.isObject()) {
        r.error("",
                substitute(translate("Machine", "must be an object, got %1"),
                           {json::typeName(value.type())}),
                "machine.type");
        return nullptr;
    }
    const json::Value* typeValue = value.find("type");
    if (!typeValue || !typeValue->isString()) {
        std::string known;
        for (const MachineType* t : machineTypes())
            known += (known.empty() ? "" : ", ") + std::string(t->id);
        r.error(
            "type",
            substitute(translate("Machine", "\"type\" (a string) is required: one of %1"), {known}),
            "machine.missing");
        return nullptr;
    }
    const MachineType* type = findMachineType(typeValue->toString());
    if (!type) {
        std::vector<std::string_view> ids;
        std::string known;
        for (const MachineType* t : machineTypes()) {
            ids.push_back(t->id);
            known += (known.empty() ? "" : ", ") + std::string(t->id);
        }
        r.error("type",
                substitute(translate("Machine", "unknown machine type \"%1\"%2; known: %3"),
                           {typeValue->toString(), didYouMean(typeValue->toString(), ids), known}),
                "machine.unknown_type");
        return nullptr;
    }
    std::unique_ptr<Machine> m = type->create();
    for (const char* key : {"id", "name"}) {
        if (const json::Value* s = value.find(key)) {
            if (!s->isString())
                r.wrongType(key, translate("Machine", "a string"), *s);
            else
                (std::string_view(key) == "id" ? m->id : m->name) = s->toString();
        }
    }
    if (const json::Value* f = value.find("format");
        f && !(f->isString() && f->toString() == "lpg-machine"))
        r.error("format", translate("Machine", "\"format\" must be \"lpg-machine\""),
                "machine.format");
    if (const json::Value* v = value.find("version"); v && !(v->isNumber() && v->toNumber() == 1))
        r.error("version", translate("Machine", "\"version\" must be 1"), "machine.format");

    const auto specs = m->parameterSpecs();
    std::vector<std::string> known;
    std::set<std::string> groups;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const ParamSpec& s = specs[i];
        const std::string key(s.key);
        known.push_back(key);
        for (auto dot = key.find('.'); dot != std::string::npos; dot = key.find('.', dot + 1))
            groups.insert(key.substr(0, dot));
        const json::Value* v = getPath(value, s.key);
        if (!v) {
            r.error(key, substitute(translate("Machine", "missing parameter \"%1\""), {key}),
                    "machine.missing");
            continue;
        }
        switch (s.type) {
        case ParamType::Number:
            if (!v->isNumber())
                r.wrongType(key, translate("Machine", "a number"), *v);
            else
                m->setNumber(i, v->toNumber());
            break;
        case ParamType::Choice:
            if (!v->isString()) {
                r.wrongType(key, translate("Machine", "a string"), *v);
            } else if (std::find(s.choices.begin(), s.choices.end(), v->toString()) ==
                       s.choices.end()) {
                std::string list;
                for (const auto& c : s.choices)
                    list += (list.empty() ? "" : ", ") + std::string(c);
                r.error(key,
                        substitute(translate("Machine", "\"%1\" must be one of %2, got \"%3\""),
                                   {key, list, v->toString()}),
                        "machine.choice");
            } else {
                m->setChoice(i, v->toString());
            }
            break;
        case ParamType::Boxes:
            if (auto b = r.readBoxes(key, *v))
                m->setBoxes(i, std::move(*b));
            break;
        }
    }
    r.unknownKeys(value, "", known, groups);
    if (messages.count(Severity::Error) == errorsBefore)
        m->validate(messages);
    if (messages.count(Severity::Error) != errorsBefore)
        return nullptr;
    return m;
}

std::unique_ptr<Machine> scaleMachine(const Machine& ref, double mass) {
    std::unique_ptr<Machine> m = ref.clone();
    const double k = mass / ref.operatingMass();
    const auto specs = m->parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const ParamSpec& s = specs[i];
        if (s.type == ParamType::Number) {
            m->setNumber(i, ref.number(i) * scaleFactor(s.scale, k));
        } else if (s.type == ParamType::Boxes) {
            auto boxes = ref.boxes(i);
            const double l = scaleFactor(ScaleLaw::Length, k);
            for (Box& b : boxes) {
                b.mass *= k;
                b.length *= l;
                b.width *= l;
                b.d *= l;
            }
            m->setBoxes(i, std::move(boxes));
        }
    }
    // Exact operating mass (k·m_ref may differ from `mass` in the last bit).
    if (const int om = m->findParameter("operating_mass"); om >= 0)
        m->setNumber(static_cast<std::size_t>(om), mass);
    m->id = ref.id + "_scaled_" + formatRoundedPoint(mass, 9) + "kg";
    m->name =
        substitute(translate("Machine", "%1, scaled to %2 kg"), {ref.name, formatRounded(mass, 9)});
    return m;
}

bool PresetCatalog::add(const json::Value& preset, Messages& messages, const std::string& source) {
    const std::string context = source.empty() ? std::string("preset") : source;
    auto m = machineFromJson(preset, messages, context);
    if (!m)
        return false;
    if (m->id.empty()) {
        messages.add({Severity::Error,
                      context + ": " + translate("Machine", "a preset needs an \"id\""), -1, "id",
                      std::nullopt, "preset.id"});
        return false;
    }
    if (findJson(m->id)) {
        messages.add({Severity::Error,
                      context + ": " +
                          substitute(translate("Machine", "duplicate preset id \"%1\""), {m->id}),
                      -1, "id", std::nullopt, "preset.id"});
        return false;
    }
    const std::string id = m->id;
    entries_.push_back({id, preset, std::shared_ptr<const Machine>(std::move(m))});
    return true;
}

const json::Value* PresetCatalog::findJson(std::string_view id) const {
    for (const Entry& e : entries_)
        if (e.id == id)
            return &e.json;
    return nullptr;
}

std::shared_ptr<const Machine> PresetCatalog::find(std::string_view id) const {
    for (const Entry& e : entries_)
        if (e.id == id)
            return e.machine;
    return nullptr;
}

std::vector<std::string> PresetCatalog::ids() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        out.push_back(e.id);
    return out;
}

std::vector<std::string> PresetCatalog::idsOfType(std::string_view typeId) const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        if (e.machine->type().id == typeId)
            out.push_back(e.id);
    return out;
}

MachineRef resolveMachine(const json::Value& value, const PresetCatalog& presets,
                          Messages& messages) {
    MachineRef ref;
    auto error = [&](const std::string& field, const std::string& text, const char* code) {
        messages.add({Severity::Error, "machine: " + text, -1, field, std::nullopt, code});
    };
    if (value.isString()) {
        // Shorthand: "machine": "material_handler_35t".
        json::Value obj{json::Object{}};
        obj.set("preset", value);
        return resolveMachine(obj, presets, messages);
    }
    if (!value.isObject()) {
        error("machine",
              substitute(translate("Machine", "must be a preset reference or a machine "
                                              "object, got %1"),
                         {json::typeName(value.type())}),
              "machine.type");
        return ref;
    }
    const json::Value* preset = value.find("preset");
    if (!preset) {
        auto m = machineFromJson(value, messages, "machine");
        if (m)
            ref.machine = std::shared_ptr<const Machine>(std::move(m));
        return ref;
    }
    bool ok = true;
    for (const auto& [k, v] : value.toObject()) {
        if (k != "preset" && k != "scale_to_mass" && k != "overrides") {
            error("machine." + k,
                  substitute(translate("Machine", "unknown key \"%1\" next to \"preset\" (allowed: "
                                                  "preset, scale_to_mass, overrides)%2"),
                             {k, didYouMean(k, {"preset", "scale_to_mass", "overrides"})}),
                  "machine.unknown");
            ok = false;
        }
    }
    if (!preset->isString()) {
        error("machine.preset",
              substitute(translate("Machine", "\"preset\" must be a string, got %1"),
                         {json::typeName(preset->type())}),
              "machine.type");
        return ref;
    }
    ref.preset = preset->toString();
    std::shared_ptr<const Machine> base = presets.find(ref.preset);
    if (!base) {
        std::string known;
        std::vector<std::string> ids = presets.ids();
        for (const auto& id : ids)
            known += (known.empty() ? "" : ", ") + id;
        std::vector<std::string_view> views(ids.begin(), ids.end());
        error(
            "machine.preset",
            substitute(translate("Machine", "unknown machine preset \"%1\"%2; available: %3"),
                       {ref.preset, didYouMean(ref.preset, views), known.empty() ? "none" : known}),
            "machine.unknown_preset");
        return ref;
    }
    if (const json::Value* s = value.find("scale_to_mass")) {
        if (!s->isNumber() || !(s->toNumber() > 0) || s->toNumber() > 1e7) {
            error("machine.scale_to_mass",
                  substitute(translate("Machine",
                                       "\"scale_to_mass\" must be a mass in (0, 1e7] kg, got %1"),
                             {s->isNumber() ? formatNumber(s->toNumber())
                                            : std::string(json::typeName(s->type()))}),
                  "machine.range");
            return ref;
        }
        ref.scale_to_mass = s->toNumber();
        base = std::shared_ptr<const Machine>(scaleMachine(*base, *ref.scale_to_mass));
    }
    ref.base = base;
    const json::Value* overrides = value.find("overrides");
    if (!overrides) {
        if (ok)
            ref.machine = base;
        return ref;
    }
    if (!overrides->isObject()) {
        error("machine.overrides",
              substitute(translate("Machine", "\"overrides\" must be an object, got %1"),
                         {json::typeName(overrides->type())}),
              "machine.type");
        return ref;
    }
    for (const char* forbidden : {"type", "id", "format", "version"}) {
        if (overrides->find(forbidden)) {
            error(std::string("machine.overrides.") + forbidden,
                  substitute(translate("Machine", "\"%1\" cannot be overridden"), {forbidden}),
                  "machine.unknown");
            ok = false;
        }
    }
    if (!ok)
        return ref; // the messages so far say what to fix; the merged machine would only repeat
                    // them
    json::Value merged = machineToJson(*base);
    json::deepMerge(merged, *overrides);
    auto m = machineFromJson(merged, messages, "machine overrides");
    if (m && ok)
        ref.machine = std::shared_ptr<const Machine>(std::move(m));
    return ref;
}

json::Value machineRefToJson(const MachineRef& ref) {
    if (ref.preset.empty() || !ref.base)
        return ref.machine ? machineToJson(*ref.machine) : json::Value();
    json::Value out{json::Object{}};
    out.set("preset", json::Value(ref.preset));
    if (ref.scale_to_mass)
        out.set("scale_to_mass", json::Value(*ref.scale_to_mass));
    if (ref.machine) {
        json::Value d = json::diff(machineToJson(*ref.machine), machineToJson(*ref.base));
        d.remove("type");
        d.remove("id");
        if (!d.toObject().empty())
            out.set("overrides", std::move(d));
    }
    return out;
}

} // namespace lpg
