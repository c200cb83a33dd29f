// Every machine parameter is documented where the user meets it (the machine editor's tooltip):
// a label, a group, a one-sentence meaning, a unit for a number that has one, and its symbol
// in model.md / the paper — for every machine type LPG has. Task kinds and channels have their
// labels too. A new parameter without them fails here.

#include "modeltest.h"

#include "machines/machine.h"

#include <QtTest>

#include <set>
#include <string>

using namespace lpg;

class TestParameterDocs : public QObject {
    Q_OBJECT

private slots:
    void everyParameter_data();
    void everyParameter();
};

void TestParameterDocs::everyParameter_data() {
    QTest::addColumn<QString>("type");
    for (const MachineType* t : machineTypes())
        QTest::newRow(std::string(t->id).c_str())
            << QString::fromLatin1(t->id.data(), static_cast<qsizetype>(t->id.size()));
}

void TestParameterDocs::everyParameter() {
    QFETCH(QString, type);
    const PresetCatalog& presets = lpgtest::presets(); // a preset with errors ends the program
    const MachineType* t = findMachineType(type.toStdString());
    QVERIFY(t);
    const std::shared_ptr<const Machine> m = presets.find(t->default_preset);
    QVERIFY(m);
    std::set<std::string_view> keys;
    for (const ParamSpec& s : m->parameterSpecs()) {
        const QByteArray key(s.key.data(), static_cast<qsizetype>(s.key.size()));
        QVERIFY2(keys.insert(s.key).second, key.constData()); // one spec per key
        QVERIFY2(!s.label.empty(), key.constData());
        QVERIFY2(!s.group.empty(), key.constData());
        QVERIFY2(s.help.size() >= 12, key.constData()); // a sentence, not a word
        if (s.type == ParamType::Number) {
            // A keyword choice (layout, undercarriage, drive type) has no symbol; a number has.
            QVERIFY2(!s.symbol.empty(), key.constData());
            // Dimensionless numbers (ratios, efficiencies, counts) say so in their range.
            QVERIFY2(!s.unit.empty() || s.max <= 100 || s.integer, key.constData());
        }
    }
    for (const TaskKind& k : m->taskKinds()) {
        QVERIFY2(!k.label.empty(), k.name.data());
        QVERIFY2(!k.help.empty(), k.name.data());
    }
    for (const ChannelSpec& c : m->channels()) {
        QVERIFY2(!c.label.empty(), c.name.c_str());
        QVERIFY2(!c.unit.empty() || c.name.find("ratio") != std::string::npos, c.name.c_str());
    }
}

QTEST_GUILESS_MAIN(TestParameterDocs)
#include "test_parameterdocs.moc"
