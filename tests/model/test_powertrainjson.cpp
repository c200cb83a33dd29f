// Bad powertrain input (powertrain.md §6.1): every unknown keyword, unknown key, value outside
// its range, wrong type, duplicate or missing variant id, unknown preset and impossible
// combination is an error with its code, naming the key (the message's field) and the variant,
// and no variant comes out; nothing crashes on any value of any key. The battery that runs empty
// over the shift and the C-rate overload are warnings that leave the computation ok. Positive
// controls show that the same inputs with a valid value are accepted.

#include "modeltest.h"

#include "io/library.h"
#include "powertrain/powertrainjson.h"
#include "profile/compute.h"
#include "json/jsonparser.h"

#include <QtTest>

#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

using namespace lpg;
using namespace lpg::pt;

namespace {

const PowertrainDefaults& defaults() {
    return lpgtest::powertrainDefaults();
}

json::Value parse(const QString& text) {
    const json::ParseResult r = json::parse(text.toStdString());
    if (!r)
        qFatal("test input does not parse: %s", qPrintable(text));
    return r.value;
}

//! The errors of a message list.
std::vector<Message> errors(const Messages& m) {
    std::vector<Message> out;
    for (const Message& x : m.items())
        if (x.severity == Severity::Error)
            out.push_back(x);
    return out;
}

QString describe(const Messages& m) {
    QStringList out;
    for (const Message& x : m.items())
        out << QString::fromStdString(severityName(x.severity) + " [" + x.code + "] {" + x.field +
                                      "}: " + x.text);
    return out.join(QLatin1Char('\n'));
}

const Computation& materialHandler(const std::vector<PowertrainConfig>& variants,
                                   Computation& out) {
    static const io::LoadedPlan lp =
        io::loadPlanFile(io::examplePlanPath("material_handler_cycle"), lpgtest::presets());
    if (!lp.ok())
        qFatal("cannot load material_handler_cycle");
    ComputeOptions opt;
    opt.powertrains = variants;
    out = compute(lp.plan, opt);
    return out;
}

PowertrainConfig materialHandlerVariant(const char* overrides) {
    Messages m;
    const json::Value v = parse(QString::fromUtf8(overrides));
    const std::vector<PowertrainConfig> c =
        planVariants(&v, nullptr, "material_handler", defaults(), m);
    if (c.size() != 1 || m.hasErrors())
        qFatal("bad test variant %s", overrides);
    return c.front();
}

} // namespace

class TestPowertrainJson : public QObject {
    Q_OBJECT
private slots:
    void defaultsAreValid();
    void validPlanVariants();
    void planErrors_data();
    void planErrors();
    void everyKeyRejectsNonsense();
    void nonFiniteNumbers();
    void efficiencyBounds_data();
    void efficiencyBounds();
    void impossibleCombinations_data();
    void impossibleCombinations();
    void commandLineWords_data();
    void commandLineWords();
    void batteryWarnings();
    void cRate60sOfAShortCycle();
};

// Every bundled default reads without a message and names its machine type.
void TestPowertrainJson::defaultsAreValid() {
    QVERIFY(defaults().size() >= 6);
    for (const char* type : {"material_handler", "excavator", "wheel_loader", "tractor",
                             "forest_forwarder", "forklift"}) {
        Messages m;
        const std::vector<PowertrainConfig> v = planVariants(nullptr, nullptr, type, defaults(), m);
        QVERIFY2(m.empty() && v.size() == 1, qPrintable(describe(m)));
        QCOMPARE(QString::fromStdString(v.front().id), QStringLiteral("default"));
    }
}

// Positive control: "powertrain" over the defaults, each "compare" entry over that (§6.1).
void TestPowertrainJson::validPlanVariants() {
    Messages m;
    const json::Value pt = parse(R"({"engine": {"P_r_kW": 150}, "aux_kW": 4,
                                     "battery": {"E_nom_kWh": "auto"}})");
    const json::Value cmp = parse(R"([{"id": "ls"}, {"id": "bev", "supply": "electro_hydraulic",
                                       "drive": "battery", "battery": {"chemistry": "nmc",
                                       "E_nom_kWh": 200}}])");
    const std::vector<PowertrainConfig> v =
        planVariants(&pt, &cmp, "material_handler", defaults(), m);
    QVERIFY2(m.empty(), qPrintable(describe(m)));
    QCOMPARE(v.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(v[0].id), QStringLiteral("ls"));
    QCOMPARE(QString::fromStdString(v[1].id), QStringLiteral("bev"));
    QVERIFY(v[0].supply == Supply::LoadSensing && v[0].drive == Drive::Diesel); // §2.5
    QVERIFY(v[1].supply == Supply::ElectroHydraulic && v[1].drive == Drive::Battery);
    for (const PowertrainConfig& c : v) {
        QCOMPARE(c.engine.P_r_kW, 150.0);
        QCOMPARE(c.aux_kW, 4.0);
        QCOMPARE(c.pump.Q_r_l_min, 500.0); // the material handler's default
    }
    QCOMPARE(v[0].battery.E_nom_kWh, 0.0); // "auto"
    QCOMPARE(v[1].battery.E_nom_kWh, 200.0);
    QVERIFY(v[1].battery.chemistry == Chemistry::Nmc);
    // The boundary values of the ranges are accepted.
    Messages b;
    const json::Value edge = parse(R"({"eta_traction": 1, "engine": {"eta_i": 1e-6, "a0": 0},
                                       "battery": {"E_nom_kWh": 0}, "shift": {"work_share": 1},
                                       "ideal": false})");
    QCOMPARE(planVariants(&edge, nullptr, "material_handler", defaults(), b).size(),
             std::size_t{1});
    QVERIFY2(b.empty(), qPrintable(describe(b)));
}

void TestPowertrainJson::planErrors_data() {
    QTest::addColumn<QString>("powertrain"); // "" = no "powertrain" key
    QTest::addColumn<QString>("compare");    // "" = no "compare" key
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QStringList>("words"); // the message names these
    auto row = [](const char* name, const char* pt, const char* cmp, const char* code,
                  const char* field, QStringList words) {
        QTest::newRow(name) << QString::fromUtf8(pt) << QString::fromUtf8(cmp)
                            << QString::fromUtf8(code) << QString::fromUtf8(field) << words;
    };
    // Keywords.
    row("unknown supply", R"({"supply": "closed_centre"})", "", "powertrain.choice",
        "powertrain.supply", {"\"supply\"", "closed_centre", "open_centre", "electro_hydraulic"});
    row("unknown drive", R"({"drive": "steam"})", "", "powertrain.choice", "powertrain.drive",
        {"\"drive\"", "steam", "diesel_electric", "fuel_cell"});
    row("unknown fuel", R"({"fuel": "kerosene"})", "", "powertrain.choice", "powertrain.fuel",
        {"\"fuel\"", "kerosene", "gas_oil", "hvo", "h2"});
    row("unknown chemistry", R"({"drive": "battery", "battery": {"chemistry": "nicd"}})", "",
        "powertrain.choice", "powertrain.battery.chemistry",
        {"\"battery.chemistry\"", "nicd", "lfp", "nmc", "lead_acid"});
    row("unknown engine speed", R"({"engine": {"speed": "fast"}})", "", "powertrain.choice",
        "powertrain.engine.speed", {"engine.speed", "fast", "constant", "droop"});
    row("unknown pump drive", R"({"pump": {"drive": "hydrostatic"}})", "", "powertrain.choice",
        "powertrain.pump.drive", {"pump.drive", "hydrostatic", "variable_speed"});
    row("supply as a number", R"({"supply": 2})", "", "powertrain.choice", "powertrain.supply",
        {"\"supply\"", "number"});
    row("keyword in a variant", "", R"([{"id": "a"}, {"id": "b", "drive": "batery"}])",
        "powertrain.choice", "compare[2].drive", {"compare[2]", "batery"});
    // Keys.
    row("unknown key", R"({"aux_kw": 3})", "", "powertrain.unknown_key", "powertrain.aux_kw",
        {"aux_kw", "unknown key", "aux_kW"});
    row("unknown nested key", R"({"engine": {"P_rated_kW": 140}})", "", "powertrain.unknown_key",
        "powertrain.engine.P_rated_kW", {"engine.P_rated_kW", "engine.P_r_kW"});
    row("unknown group", R"({"turbo": {"boost_bar": 1}})", "", "powertrain.unknown_key",
        "powertrain.turbo", {"turbo"});
    row("unknown key in a variant", "", R"([{"id": "a", "eta_tracton": 0.9}])",
        "powertrain.unknown_key", "compare[1].eta_tracton", {"compare[1]", "eta_tracton"});
    row("group not an object", R"({"engine": 140})", "", "powertrain.type", "powertrain.engine",
        {"\"engine\"", "object", "number"});
    // Ranges: efficiencies in (0, 1], ratings and capacities ≥ 0 or > 0.
    row("eta_i zero", R"({"engine": {"eta_i": 0}})", "", "powertrain.range",
        "powertrain.engine.eta_i", {"engine.eta_i", "(0, 1]", "got 0"});
    row("eta_traction above one", R"({"eta_traction": 1.2})", "", "powertrain.range",
        "powertrain.eta_traction", {"eta_traction", "(0, 1]", "1.2"});
    row("eta_cylinder negative", R"({"eta_cylinder": -0.5})", "", "powertrain.range",
        "powertrain.eta_cylinder", {"eta_cylinder", "-0.5"});
    row("negative battery energy", R"({"drive": "battery", "battery": {"E_nom_kWh": -5}})", "",
        "powertrain.range", "powertrain.battery.E_nom_kWh", {"battery.E_nom_kWh", "kWh", "-5"});
    row("negative engine rating", R"({"engine": {"P_r_kW": -140}})", "", "powertrain.range",
        "powertrain.engine.P_r_kW", {"engine.P_r_kW", "kW", "-140"});
    row("zero engine rating", R"({"engine": {"P_r_kW": 0}})", "", "powertrain.range",
        "powertrain.engine.P_r_kW", {"engine.P_r_kW", "(0"});
    row("negative pump flow", R"({"pump": {"Q_r_l_min": -500}})", "", "powertrain.range",
        "powertrain.pump.Q_r_l_min", {"pump.Q_r_l_min", "l/min", "-500"});
    row("negative e-machine rating", R"({"e_machine": {"P_r_kW": -1}})", "", "powertrain.range",
        "powertrain.e_machine.P_r_kW", {"e_machine.P_r_kW", "-1"});
    row("negative fuel-cell rating", R"({"drive": "fuel_cell", "fuel_cell": {"P_r_kW": -20}})", "",
        "powertrain.range", "powertrain.fuel_cell.P_r_kW", {"fuel_cell.P_r_kW", "-20"});
    row("negative aux", R"({"aux_kW": -3})", "", "powertrain.range", "powertrain.aux_kW",
        {"aux_kW", "-3"});
    row("shift longer than a day", R"({"shift": {"hours": 25}})", "", "powertrain.range",
        "powertrain.shift.hours", {"shift.hours", "25"});
    row("state of charge above one", R"({"battery": {"soc0": 1.5}})", "", "powertrain.range",
        "powertrain.battery.soc0", {"battery.soc0", "1.5"});
    row("range in a variant", "", R"([{"id": "weak", "engine": {"P_r_kW": -1}}])",
        "powertrain.range", "compare[1].engine.P_r_kW", {"compare[1]", "engine.P_r_kW"});
    // Types.
    row("string for a number", R"({"engine": {"P_r_kW": "140"}})", "", "powertrain.type",
        "powertrain.engine.P_r_kW", {"engine.P_r_kW", "a string"});
    row("auto where no auto", R"({"engine": {"P_r_kW": "auto"}})", "", "powertrain.type",
        "powertrain.engine.P_r_kW", {"engine.P_r_kW"});
    row("bool for a number", R"({"pump": {"p_r_bar": true}})", "", "powertrain.type",
        "powertrain.pump.p_r_bar", {"pump.p_r_bar"});
    row("null for a number", R"({"ls": {"dp_bar": null}})", "", "powertrain.type",
        "powertrain.ls.dp_bar", {"ls.dp_bar"});
    row("list for a number", R"({"aux_kW": [3]})", "", "powertrain.type", "powertrain.aux_kW",
        {"aux_kW"});
    row("ideal not a bool", R"({"ideal": "yes"})", "", "powertrain.type", "powertrain.ideal",
        {"ideal", "true or false"});
    row("powertrain not an object", "5", "", "powertrain.type", "powertrain", {"object"});
    row("id not a string", R"({"id": 7})", "", "powertrain.type", "powertrain.id", {"\"id\""});
    // Variants.
    row("duplicate variant id", "", R"([{"id": "a"}, {"id": "b"}, {"id": "a", "drive": "hvo"}])",
        "powertrain.duplicate", "compare[3].id", {"compare[3]", "\"a\"", "twice"});
    row("variant without id", "", R"([{"id": "a"}, {"drive": "battery"}])", "powertrain.missing",
        "compare[2].id", {"compare[2]", "\"id\""});
    row("variant not an object", "", R"([{"id": "a"}, "battery"])", "powertrain.missing",
        "compare[2].id", {"compare[2]"});
    row("empty compare", "", "[]", "powertrain.type", "compare", {"compare", "list"});
    row("compare not a list", "", R"({"id": "a"})", "powertrain.type", "compare", {"compare"});
    // Presets.
    row("unknown preset", R"({"preset": "material_handler_defualt"})", "", "powertrain.preset",
        "powertrain.preset", {"material_handler_defualt", "material_handler_default"});
    row("preset not a string", R"({"preset": 3})", "", "powertrain.type", "powertrain.preset",
        {"preset"});
}

// Each bad input gives an error with its code, naming the key (field "<context>.<key>") and the
// variant, and no variants.
void TestPowertrainJson::planErrors() {
    QFETCH(QString, powertrain);
    QFETCH(QString, compare);
    QFETCH(QString, code);
    QFETCH(QString, field);
    QFETCH(QStringList, words);
    const json::Value pt = powertrain.isEmpty() ? json::Value() : parse(powertrain);
    const json::Value cmp = compare.isEmpty() ? json::Value() : parse(compare);
    Messages m;
    const std::vector<PowertrainConfig> v =
        planVariants(powertrain.isEmpty() ? nullptr : &pt, compare.isEmpty() ? nullptr : &cmp,
                     "material_handler", defaults(), m);
    QVERIFY2(v.empty(), qPrintable(describe(m)));
    const std::vector<Message> e = errors(m);
    QVERIFY2(!e.empty(), "no error");
    const Message* hit = nullptr;
    for (const Message& x : e)
        if (!hit && x.code == code.toStdString())
            hit = &x;
    QVERIFY2(hit, qPrintable(QStringLiteral("no %1 in\n%2").arg(code, describe(m))));
    QCOMPARE(QString::fromStdString(hit->field), field);
    const QString text = QString::fromStdString(hit->text);
    for (const QString& w : words)
        QVERIFY2(text.contains(w), qPrintable(QStringLiteral("«%1» not in «%2»").arg(w, text)));
    // One line, no stray blank before a comma (a dimensionless range).
    QVERIFY2(!text.contains(QLatin1Char('\n')), qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral(" ,")), qPrintable(text));
}

// No value of any type crashes any key: numbers outside every range, each JSON type, keywords
// that are no keyword; each is an error naming the key, and the config keeps its value.
void TestPowertrainJson::everyKeyRejectsNonsense() {
    const std::vector<std::pair<const char*, json::Value>> values = {
        {"null", json::Value()},
        {"true", json::Value(true)},
        {"string", json::Value("nonsense")},
        {"list", json::Value(json::Array{json::Value(1)})},
        {"object", json::Value(json::Object{})},
        {"-1e9", json::Value(-1e9)},
        {"1e9", json::Value(1e9)},
        {"-1e308", json::Value(-1e308)},
        {"NaN", json::Value(std::numeric_limits<double>::quiet_NaN())},
        {"inf", json::Value(std::numeric_limits<double>::infinity())},
    };
    int checked = 0;
    for (const PowertrainParam& p : powertrainParams()) {
        const std::string key(p.spec.key);
        for (const auto& [what, value] : values) {
            // {"engine": {"P_r_kW": value}} from the dotted key.
            json::Value doc = value;
            std::string rest = key;
            for (std::size_t dot = rest.rfind('.'); dot != std::string::npos;
                 dot = rest.rfind('.')) {
                json::Value outer{json::Object{}};
                outer.set(rest.substr(dot + 1), doc);
                doc = outer;
                rest = rest.substr(0, dot);
            }
            json::Value top{json::Object{}};
            top.set(rest, doc);
            PowertrainConfig c;
            PowertrainConfig before = c;
            Messages m;
            const bool ok = readPowertrain(top, c, m, "powertrain");
            const QString label = QStringLiteral("%1 = %2").arg(QString::fromStdString(key), what);
            QVERIFY2(!ok, qPrintable(label));
            const std::vector<Message> e = errors(m);
            QVERIFY2(e.size() == 1, qPrintable(label + "\n" + describe(m)));
            QCOMPARE(QString::fromStdString(e.front().field),
                     QString::fromStdString("powertrain." + key));
            QVERIFY2(e.front().code == "powertrain.type" || e.front().code == "powertrain.range" ||
                         e.front().code == "powertrain.choice",
                     qPrintable(label + ": " + QString::fromStdString(e.front().code)));
            QVERIFY2(e.front().text.find(key) != std::string::npos,
                     qPrintable(label + ": " + QString::fromStdString(e.front().text)));
            if (p.number)
                QCOMPARE(*p.number(c), *p.number(before));
            else
                QCOMPARE(p.getChoice(c), p.getChoice(before));
            ++checked;
        }
    }
    QVERIFY(checked >= 40 * 10);
}

// NaN and infinity cannot come from a JSON file (the parser refuses them); from anywhere else
// they are range errors, never accepted.
void TestPowertrainJson::nonFiniteNumbers() {
    for (const char* text :
         {R"({"engine": {"P_r_kW": NaN}})", R"({"aux_kW": Infinity})", R"({"aux_kW": 1e400})"}) {
        const json::ParseResult r = json::parse(text);
        QVERIFY2(!r, text);
    }
    for (double x :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
        json::Value engine{json::Object{}};
        engine.set("eta_i", json::Value(x));
        json::Value v{json::Object{}};
        v.set("engine", engine);
        PowertrainConfig c;
        Messages m;
        QVERIFY(!readPowertrain(v, c, m, "powertrain"));
        QVERIFY(lpgtest::findCode(m, "powertrain.range"));
        QCOMPARE(c.engine.eta_i, 0.42);
    }
}

void TestPowertrainJson::efficiencyBounds_data() {
    QTest::addColumn<QString>("key");
    for (const char* k : {"engine.eta_i", "eta_traction", "eta_cylinder", "eta_motor", "eta_pto"})
        QTest::newRow(k) << QString::fromUtf8(k);
}

// Every efficiency is in (0, 1]: 0 and 1 + 1e-9 are errors, 1e-9 and 1 are accepted.
void TestPowertrainJson::efficiencyBounds() {
    QFETCH(QString, key);
    const std::string k = key.toStdString();
    const int i = findPowertrainParam(k);
    QVERIFY(i >= 0);
    const PowertrainParam& p = powertrainParams()[static_cast<std::size_t>(i)];
    auto read = [&](double x, Messages& m) {
        json::Value v{json::Object{}};
        const std::size_t dot = k.find('.');
        if (dot == std::string::npos) {
            v.set(k, json::Value(x));
        } else {
            json::Value inner{json::Object{}};
            inner.set(k.substr(dot + 1), json::Value(x));
            v.set(k.substr(0, dot), inner);
        }
        PowertrainConfig c;
        const bool ok = readPowertrain(v, c, m, "compare[1]");
        return std::pair{ok, *p.number(c)};
    };
    for (double bad : {0.0, -0.1, 1.0 + 1e-9, 1.5}) {
        Messages m;
        QVERIFY2(!read(bad, m).first, qPrintable(QString::number(bad)));
        const Message* e = lpgtest::findCode(m, "powertrain.range");
        QVERIFY(e);
        QCOMPARE(QString::fromStdString(e->field), QString::fromStdString("compare[1]." + k));
        QVERIFY(e->text.find("compare[1]") != std::string::npos);
    }
    for (double good : {1e-9, 0.5, 1.0}) {
        Messages m;
        const auto [ok, value] = read(good, m);
        QVERIFY2(ok && m.empty(), qPrintable(describe(m)));
        QCOMPARE(value, good);
    }
}

void TestPowertrainJson::impossibleCombinations_data() {
    QTest::addColumn<QString>("variant");
    QTest::addColumn<QString>("code");  // "" = valid
    QTest::addColumn<QString>("field"); // "<id>.<key>"
    QTest::addColumn<QStringList>("words");
    auto row = [](const char* name, const char* v, const char* code, const char* field,
                  QStringList words) {
        QTest::newRow(name) << QString::fromUtf8(v) << QString::fromUtf8(code)
                            << QString::fromUtf8(field) << words;
    };
    // EH needs a DC bus (§1.3 c, §2).
    row("EH on diesel", R"({"id": "x", "supply": "electro_hydraulic", "drive": "diesel"})",
        "powertrain.combination", "x.supply", {"x", "electro_hydraulic", "diesel"});
    row("EH on HVO", R"({"id": "x", "supply": "electro_hydraulic", "drive": "hvo"})",
        "powertrain.combination", "x.supply", {"hvo"});
    row("EH on H2 engine", R"({"id": "x", "supply": "electro_hydraulic", "drive": "h2_engine"})",
        "powertrain.combination", "x.supply", {"h2_engine"});
    row("idle above rated", R"({"id": "x", "engine": {"n_idle_rpm": 2000}})", "powertrain.range",
        "x.engine.n_idle_rpm", {"x", "2000", "1800"});
    row("idle at rated", R"({"id": "x", "engine": {"n_idle_rpm": 1800}})", "powertrain.range",
        "x.engine.n_idle_rpm", {"1800"});
    row("working speed above high idle", R"({"id": "x", "engine": {"n_work_rpm": 2000}})",
        "powertrain.range", "x.engine.n_work_rpm", {"2000", "1926"});
    // Positive controls.
    for (const char* d : {"diesel_electric", "battery", "grid", "fuel_cell"})
        QTest::newRow(qPrintable(QStringLiteral("EH on %1").arg(d)))
            << QStringLiteral(R"({"id": "x", "supply": "electro_hydraulic", "drive": "%1"})").arg(d)
            << QString() << QString() << QStringList();
    row("LS on a battery", R"({"id": "x", "drive": "battery"})", "", "", {});
    row("droop up to high idle", R"({"id": "x", "engine": {"speed": "droop", "n_work_rpm": 2000}})",
        "", "", {});
    row("constant at high idle", R"({"id": "x", "engine": {"n_work_rpm": 1926}})", "", "", {});
}

// checkPowertrain() against the material handler's ports.
void TestPowertrainJson::impossibleCombinations() {
    QFETCH(QString, variant);
    QFETCH(QString, code);
    QFETCH(QString, field);
    QFETCH(QStringList, words);
    const json::Value v = parse(variant);
    Messages m;
    const std::vector<PowertrainConfig> c =
        planVariants(&v, nullptr, "material_handler", defaults(), m);
    QVERIFY2(c.size() == 1 && m.empty(), qPrintable(describe(m)));
    Messages check;
    const io::LoadedPlan lp =
        io::loadPlanFile(io::examplePlanPath("material_handler_cycle"), lpgtest::presets());
    QVERIFY(lp.ok());
    const std::vector<ActuatorPort> ports = lp.plan.machine.machine->actuators();
    checkPowertrain(c.front(), ports, check, c.front().id);
    if (code.isEmpty()) {
        QVERIFY2(check.empty(), qPrintable(describe(check)));
        return;
    }
    const Message* e = lpgtest::findCode(check, code.toStdString());
    QVERIFY2(e && e->severity == Severity::Error, qPrintable(describe(check)));
    QCOMPARE(QString::fromStdString(e->field), field);
    const QString text = QString::fromStdString(e->text);
    for (const QString& w : words)
        QVERIFY2(text.contains(w), qPrintable(QStringLiteral("«%1» not in «%2»").arg(w, text)));
}

void TestPowertrainJson::commandLineWords_data() {
    QTest::addColumn<QString>("words");
    for (const char* w :
         {"load_sensing", "load_sensing:", ":diesel", "closed_centre:diesel", "load_sensing:steam",
          "load_sensing:diesel:hvo", "LOAD_SENSING:DIESEL", "", "load_sensing diesel"})
        QTest::newRow(*w ? w : "(empty)") << QString::fromUtf8(w);
}

// --powertrain SUPPLY:DRIVE with words that are none: powertrain.choice, naming the words and
// listing the keywords; the valid pairs take the machine type's defaults.
void TestPowertrainJson::commandLineWords() {
    QFETCH(QString, words);
    PowertrainConfig c;
    c.id = "untouched";
    Messages m;
    QVERIFY(!variantFromWords(words.toStdString(), "material_handler", defaults(), c, m));
    QCOMPARE(QString::fromStdString(c.id), QStringLiteral("untouched"));
    const Message* e = lpgtest::findCode(m, "powertrain.choice");
    QVERIFY2(e && e->severity == Severity::Error, qPrintable(describe(m)));
    const QString text = QString::fromStdString(e->text);
    for (const QString& w :
         {QStringLiteral("\"") + words + QStringLiteral("\""), QStringLiteral("open_centre"),
          QStringLiteral("electro_hydraulic"), QStringLiteral("fuel_cell"), QStringLiteral("none")})
        QVERIFY2(text.contains(w), qPrintable(QStringLiteral("«%1» not in «%2»").arg(w, text)));

    // Positive control: a valid pair on the forklift keeps the forklift's defaults (§2.5).
    PowertrainConfig ok;
    Messages none;
    QVERIFY(variantFromWords("electro_hydraulic:battery", "forklift", defaults(), ok, none));
    QVERIFY2(none.empty(), qPrintable(describe(none)));
    QCOMPARE(QString::fromStdString(ok.id), QStringLiteral("electro_hydraulic:battery"));
    QVERIFY(ok.supply == Supply::ElectroHydraulic && ok.drive == Drive::Battery);
    QCOMPARE(ok.engine.P_r_kW, 36.0);
    QCOMPARE(ok.battery.E_nom_kWh, 50.0);
    QVERIFY(ok.battery.chemistry == Chemistry::LeadAcid);
}

// A 10 kWh LFP pack on the load-sensing material handler (§2.3): the bus needs about 31 kW on
// average (T5: 30.9 kWh/h chemical) with peaks near 100 kW, i.e. far more than the 2C peak
// (20 kW) and 1C continuous; 9.5 kWh last about 0.3 h of the 8 h shift. Warnings, not errors:
// the computation is ok and every figure is there. A 300 kWh pack (the T5 reference) raises none.
void TestPowertrainJson::batteryWarnings() {
    PowertrainConfig small = materialHandlerVariant(R"({"id": "bev_small", "drive": "battery",
                                   "battery": {"E_nom_kWh": 10}})");
    PowertrainConfig big = materialHandlerVariant(R"({"id": "bev_300", "drive": "battery",
                                                      "battery": {"E_nom_kWh": 300}})");
    Computation c;
    materialHandler({small, big}, c);
    QVERIFY2(c.ok(), qPrintable(describe(c.messages)));
    QCOMPARE(c.powertrain.size(), std::size_t{2});
    for (const char* code : {"powertrain.c_rate", "powertrain.c_rate_60s", "powertrain.soc"}) {
        const std::vector<Message> w = lpgtest::withCode(c.messages, code);
        QVERIFY2(w.size() == 1,
                 qPrintable(QStringLiteral("%1:\n%2").arg(code).arg(describe(c.messages))));
        QVERIFY(w.front().severity == Severity::Warning);
        QVERIFY2(w.front().text.find("bev_small") != std::string::npos, w.front().text.c_str());
        QVERIFY(w.front().text.find("bev_300") == std::string::npos);
    }
    // The peak C-rate warning carries the time of its first sample.
    QVERIFY(lpgtest::findCode(c.messages, "powertrain.c_rate")->time_s.has_value());
    // "runs empty after … h": 0.95 · 10 kWh at the chemical rate per hour.
    const Message* soc = lpgtest::findCode(c.messages, "powertrain.soc");
    QCOMPARE(QString::fromStdString(soc->field), QStringLiteral("battery.E_nom_kWh"));
    const ShiftFigures& f = c.powertrain[0].figures;
    QVERIFY(f.battery_chemical_kWh > 25 && f.battery_chemical_kWh < 40);
    const double hours = 0.95 * 10 / f.battery_chemical_kWh;
    QVERIFY2(
        soc->text.find(QString::number(hours, 'g', 3).toStdString()) != std::string::npos,
        qPrintable(
            QStringLiteral("%1 h not in %2").arg(hours).arg(QString::fromStdString(soc->text))));
    QVERIFY(f.soc_min < 0);
    QVERIFY(f.peak_c_rate > 2);
    // The 300 kWh pack: no battery warning of its own.
    for (const Message& m : c.messages.items())
        QVERIFY2(m.text.find("bev_300") == std::string::npos, m.text.c_str());
    QVERIFY(c.powertrain[1].figures.soc_min > 0);
}

// §2.3/§3.2: the 60 s mean C-rate of a shift in which the 31.1 s cycle repeats is the largest
// 60-s window mean of the periodic C-rate trace (battery_c_rate channel).
void TestPowertrainJson::cRate60sOfAShortCycle() {
    PowertrainConfig eh = materialHandlerVariant(
        R"({"id": "eh", "supply": "electro_hydraulic", "drive": "battery",
            "battery": {"E_nom_kWh": 100}})");
    Computation c;
    materialHandler({eh}, c);
    QVERIFY2(c.ok(), qPrintable(describe(c.messages)));
    const Eigen::ArrayXd& rate = c.profile.column("battery_c_rate");
    QVERIFY(rate.size() > 1000);
    const double dt = c.profile.dt;
    const auto W = static_cast<Eigen::Index>(std::lround(60 / dt));
    // One period: samples 0 … N−2 (the last sample closes the cycle).
    const Eigen::Index N = rate.size() - 1;
    double sum = 0;
    for (Eigen::Index k = 0; k < W; ++k)
        sum += rate[k % N];
    double best = sum;
    for (Eigen::Index k = 0; k < N; ++k) {
        sum += rate[(k + W) % N] - rate[k];
        best = std::max(best, sum);
    }
    const double c60 = best / static_cast<double>(W);
    const double mean = rate.head(N).mean();
    QVERIFY(c60 >= mean * (1 - 1e-9));
    const double got = c.powertrain.front().figures.c_rate_60s;
    qInfo("c_rate_60s %.4g, periodic 60-s window %.4g, cycle mean %.4g", got, c60, mean);
    QVERIFY2(std::fabs(got - c60) <= 0.02 * c60,
             qPrintable(QStringLiteral("c_rate_60s %1, periodic 60-s mean %2").arg(got).arg(c60)));
}

QTEST_GUILESS_MAIN(TestPowertrainJson)
#include "test_powertrainjson.moc"
