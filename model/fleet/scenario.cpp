#include "fleet/scenario.h"

#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace lpg::fleet {

std::string classLabel(const std::string& id) {
    return substitute(translate("Fleet", "class \"%1\""), {id});
}

namespace {

constexpr double kShareTolerance = 1e-9;

//! Reads one scenario, collecting every error with the class and key it is about.
class Reader {
public:
    explicit Reader(Messages& m)
        : m_(m) {}

    void error(const std::string& cls, const std::string& key, const std::string& text,
               const char* code) {
        const std::string where = cls.empty() ? key : classLabel(cls) + ", " + key;
        m_.add({Severity::Error, where + ": " + text, -1, cls.empty() ? key : cls + "." + key,
                std::nullopt, code});
    }

    //! Every key of `obj` must be one of `known`.
    void keys(const json::Value& obj, const std::vector<std::string_view>& known,
              const std::string& cls, const std::string& prefix) {
        for (const auto& [key, v] : obj.toObject())
            if (std::find(known.begin(), known.end(), key) == known.end())
                error(cls, prefix + key,
                      substitute(translate("Fleet", "unknown key%1"), {didYouMean(key, known)}),
                      "fleet.key");
    }

    bool object(const json::Value* v, const std::string& cls, const std::string& key) {
        if (v && v->isObject())
            return true;
        error(cls, key,
              substitute(translate("Fleet", "must be an object, got %1"),
                         {v ? json::describe(*v) : translate("Fleet", "nothing")}),
              "fleet.type");
        return false;
    }

    //! A number in [lo, hi] (whole if `whole`); false (with an error) otherwise.
    bool number(const json::Value* v, const std::string& cls, const std::string& key, double lo,
                double hi, double& out, bool whole = false) {
        if (!v) {
            error(cls, key, translate("Fleet", "is missing"), "fleet.missing");
            return false;
        }
        if (!v->isNumber()) {
            error(cls, key,
                  substitute(translate("Fleet", "must be a number, got %1"), {json::describe(*v)}),
                  "fleet.type");
            return false;
        }
        const double x = v->toNumber();
        if (!std::isfinite(x) || x < lo || x > hi || (whole && x != std::floor(x))) {
            error(cls, key,
                  substitute(whole
                                 ? translate("Fleet", "must be a whole number in [%1, %2], got %3")
                                 : translate("Fleet", "must be in [%1, %2], got %3"),
                             {formatNumber(lo), formatNumber(hi), formatNumber(x)}),
                  "fleet.range");
            return false;
        }
        out = x;
        return true;
    }

    bool string(const json::Value* v, const std::string& cls, const std::string& key,
                std::string& out, bool required = true) {
        if (!v) {
            if (required)
                error(cls, key, translate("Fleet", "is missing"), "fleet.missing");
            return false;
        }
        if (!v->isString() || (required && v->toString().empty())) {
            error(cls, key,
                  substitute(translate("Fleet", "must be a non-empty text, got %1"),
                             {json::describe(*v)}),
                  "fleet.type");
            return false;
        }
        out = v->toString();
        return true;
    }

    //! A list of objects; false (with an error) if `v` is not a non-empty array of objects.
    bool list(const json::Value* v, const std::string& cls, const std::string& key) {
        if (!v) {
            error(cls, key, translate("Fleet", "is missing"), "fleet.missing");
            return false;
        }
        if (!v->isArray() || v->toArray().empty()) {
            error(cls, key,
                  substitute(translate("Fleet", "must be a non-empty list, got %1"),
                             {json::describe(*v)}),
                  "fleet.type");
            return false;
        }
        return true;
    }

    void shareSum(double sum, const std::string& cls, const std::string& key) {
        if (std::fabs(sum - 1.0) > kShareTolerance)
            error(cls, key,
                  substitute(translate("Fleet", "the shares sum to %1, not 1"),
                             {formatRounded(sum, 12)}),
                  "fleet.share");
    }

    void schedule(const json::Value& v, const std::string& cls, WorkSchedule& s) {
        if (!object(&v, cls, "schedule"))
            return;
        keys(v, {"weekdays", "start_h", "end_h", "month_weights", "season", "note"}, cls,
             "schedule.");
        if (const json::Value* w = v.find("weekdays")) {
            if (!w->isArray() || w->toArray().empty()) {
                error(cls, "schedule.weekdays",
                      substitute(translate("Fleet", "must be a non-empty list of ISO weekdays (1 = "
                                                    "Monday … 7 = Sunday), got %1"),
                                 {json::describe(*w)}),
                      "fleet.type");
            } else {
                s.weekdays.clear();
                std::set<int> seen;
                const json::Array& a = w->toArray();
                for (std::size_t i = 0; i < a.size(); ++i) {
                    double d = 0;
                    const std::string key = "schedule.weekdays[" + std::to_string(i + 1) + "]";
                    if (!number(&a[i], cls, key, 1, 7, d, true))
                        continue;
                    if (!seen.insert(static_cast<int>(d)).second)
                        error(cls, key,
                              substitute(translate("Fleet", "weekday %1 is listed twice"),
                                         {formatNumber(d)}),
                              "fleet.duplicate");
                    else
                        s.weekdays.push_back(static_cast<int>(d));
                }
                std::sort(s.weekdays.begin(), s.weekdays.end());
            }
        }
        if (v.find("start_h"))
            number(v.find("start_h"), cls, "schedule.start_h", 0, 24, s.start_h);
        if (v.find("end_h"))
            number(v.find("end_h"), cls, "schedule.end_h", 0, 24, s.end_h);
        if (s.end_h <= s.start_h)
            error(cls, "schedule.end_h",
                  substitute(translate("Fleet", "must be after start_h (%1 h), got %2 h; an "
                                                "overnight shift is two classes"),
                             {formatNumber(s.start_h), formatNumber(s.end_h)}),
                  "fleet.schedule");
        if (const json::Value* mw = v.find("month_weights")) {
            if (!mw->isArray() || mw->toArray().size() != 12) {
                error(cls, "schedule.month_weights",
                      substitute(translate("Fleet", "must be a list of 12 numbers ≥ 0 (January … "
                                                    "December), got %1"),
                                 {json::describe(*mw)}),
                      "fleet.type");
            } else {
                for (std::size_t i = 0; i < 12; ++i)
                    number(&mw->toArray()[i], cls,
                           "schedule.month_weights[" + std::to_string(i + 1) + "]", 0, 1e9,
                           s.month_weights[i]);
            }
        }
        if (const json::Value* se = v.find("season")) {
            double a = 0, b = 0;
            if (!se->isArray() || se->toArray().size() != 2) {
                error(cls, "schedule.season",
                      substitute(translate("Fleet", "must be [first_day, last_day] (days of the "
                                                    "year, 1 … 366), got %1"),
                                 {json::describe(*se)}),
                      "fleet.type");
            } else if (number(&se->toArray()[0], cls, "schedule.season[1]", 1, 366, a, true) &&
                       number(&se->toArray()[1], cls, "schedule.season[2]", 1, 366, b, true)) {
                s.season = std::array<int, 2>{static_cast<int>(a), static_cast<int>(b)};
            }
        }
    }

    void plans(const json::Value* v, const std::string& cls, std::vector<PlanShare>& out) {
        if (!list(v, cls, "plans"))
            return;
        const json::Array& a = v->toArray();
        double sum = 0;
        bool allShares = true;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string key = "plans[" + std::to_string(i + 1) + "]";
            if (!object(&a[i], cls, key)) {
                allShares = false;
                continue;
            }
            keys(a[i], {"plan", "share", "note"}, cls, key + ".");
            PlanShare p;
            string(a[i].find("plan"), cls, key + ".plan", p.plan);
            if (a.size() == 1 && !a[i].find("share"))
                p.share = 1;
            else if (!number(a[i].find("share"), cls, key + ".share", 0, 1, p.share))
                allShares = false;
            sum += p.share;
            out.push_back(std::move(p));
        }
        if (allShares)
            shareSum(sum, cls, "plans");
    }

    void powertrains(const json::Value* v, const std::string& cls,
                     std::vector<PowertrainShare>& out) {
        if (!list(v, cls, "powertrains"))
            return;
        const json::Array& a = v->toArray();
        double sum = 0;
        bool allShares = true;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string key = "powertrains[" + std::to_string(i + 1) + "]";
            if (!object(&a[i], cls, key)) {
                allShares = false;
                continue;
            }
            keys(a[i], {"share", "powertrain", "charging", "note"}, cls, key + ".");
            PowertrainShare p;
            if (a.size() == 1 && !a[i].find("share"))
                p.share = 1;
            else if (!number(a[i].find("share"), cls, key + ".share", 0, 1, p.share))
                allShares = false;
            sum += p.share;
            if (object(a[i].find("powertrain"), cls, key + ".powertrain"))
                p.powertrain = *a[i].find("powertrain");
            if (const json::Value* c = a[i].find("charging")) {
                if (object(c, cls, key + ".charging")) {
                    keys(*c, {"start_h", "hours"}, cls, key + ".charging.");
                    Charging ch;
                    double x = 0;
                    if (c->find("start_h") &&
                        number(c->find("start_h"), cls, key + ".charging.start_h", 0, 23.999999, x))
                        ch.start_h = x;
                    if (c->find("hours") &&
                        number(c->find("hours"), cls, key + ".charging.hours", 1, 24, x, true))
                        ch.hours = static_cast<int>(x);
                    p.charging = ch;
                }
            }
            out.push_back(std::move(p));
        }
        if (allShares)
            shareSum(sum, cls, "powertrains");
    }

    FleetClass fleetClass(const json::Value& v, std::size_t index, std::set<std::string>& ids) {
        FleetClass c;
        const std::string key = "classes[" + std::to_string(index + 1) + "]";
        if (!object(&v, "", key))
            return c;
        if (!string(v.find("id"), "", key + ".id", c.id))
            c.id = key;
        else if (!ids.insert(c.id).second)
            error("", key + ".id",
                  substitute(translate("Fleet", "the class id \"%1\" is used twice"), {c.id}),
                  "fleet.duplicate");
        const std::string& cls = c.id;
        keys(v,
             {"id", "category", "note", "count", "hours_per_year", "plans", "machine",
              "powertrains", "schedule"},
             cls, "");
        string(v.find("category"), cls, "category", c.category);
        if (const json::Value* n = v.find("note"))
            string(n, cls, "note", c.note, false);
        number(v.find("count"), cls, "count", 0, 1e12, c.count);
        number(v.find("hours_per_year"), cls, "hours_per_year", 0, 8784, c.hours_per_year);
        plans(v.find("plans"), cls, c.plans);
        if (const json::Value* m = v.find("machine")) {
            if (object(m, cls, "machine"))
                c.machine = *m;
        }
        powertrains(v.find("powertrains"), cls, c.powertrains);
        if (const json::Value* s = v.find("schedule"))
            schedule(*s, cls, c.schedule);
        return c;
    }

private:
    Messages& m_;
};

} // namespace

Scenario scenarioFromJson(const json::Value& doc, Messages& messages) {
    Scenario s;
    s.source = doc;
    Reader r(messages);
    if (!r.object(&doc, "", "scenario"))
        return s;
    r.keys(doc, {"format", "version", "name", "year", "timezone", "note", "classes"}, "", "");
    const json::Value* format = doc.find("format");
    if (!format || !format->isString() || format->toString() != kScenarioFormat)
        r.error("", "format",
                substitute(translate("Fleet", "must be \"lpg-fleet\", got %1"),
                           {format ? json::describe(*format) : translate("Fleet", "nothing")}),
                "fleet.format");
    double version = 0;
    if (r.number(doc.find("version"), "", "version", 1, 1e9, version, true) &&
        version != kScenarioVersion)
        r.error("", "version",
                substitute(translate("Fleet", "version %1 is not supported (this LPG reads "
                                              "version %2)"),
                           {formatNumber(version), std::to_string(kScenarioVersion)}),
                "fleet.version");
    r.string(doc.find("name"), "", "name", s.name);
    double year = 0;
    if (r.number(doc.find("year"), "", "year", 1971, 2199, year, true))
        s.year = static_cast<int>(year);
    if (const json::Value* tz = doc.find("timezone"))
        r.string(tz, "", "timezone", s.timezone);
    if (const json::Value* n = doc.find("note"))
        r.string(n, "", "note", s.note, false);
    if (!r.list(doc.find("classes"), "", "classes"))
        return s;
    std::set<std::string> ids;
    const json::Array& classes = doc.find("classes")->toArray();
    for (std::size_t i = 0; i < classes.size(); ++i)
        s.classes.push_back(r.fleetClass(classes[i], i, ids));
    return s;
}

json::Value scenarioToJson(const Scenario& s) {
    json::Value doc = s.source;
    json::Value* classes = doc.find("classes");
    if (!classes || !classes->isArray())
        return doc;
    json::Array& a = classes->toArray();
    for (std::size_t i = 0; i < a.size() && i < s.classes.size(); ++i) {
        const FleetClass& c = s.classes[i];
        json::Value& v = a[i];
        if (!v.isObject())
            continue;
        v.set("count", json::Value(c.count));
        v.set("hours_per_year", json::Value(c.hours_per_year));
        const auto shares = [](json::Value* list, auto&& shareOf, std::size_t n) {
            if (!list || !list->isArray())
                return;
            json::Array& l = list->toArray();
            for (std::size_t k = 0; k < l.size() && k < n; ++k)
                if (l[k].isObject())
                    l[k].set("share", json::Value(shareOf(k)));
        };
        shares(
            v.find("plans"), [&](std::size_t k) { return c.plans[k].share; }, c.plans.size());
        shares(
            v.find("powertrains"), [&](std::size_t k) { return c.powertrains[k].share; },
            c.powertrains.size());
    }
    return doc;
}

} // namespace lpg::fleet
