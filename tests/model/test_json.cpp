// JSON and Python-literal readers, writer, round trips.

#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <QtTest>

using namespace lpg;

class TestJson : public QObject {
    Q_OBJECT

private slots:
    void parsesValues();
    void errors_data();
    void errors();
    void pythonLiterals();
    void listingPrefixes();
    void writerRoundTrip();
    void mergeAndDiff();
};

void TestJson::parsesValues() {
    const auto r =
        json::parse(R"({"a": 1.5, "b": [true, false, null], "c": "x\u00e9\n", "d": -2e-3})");
    QVERIFY(r);
    QCOMPARE(r.value.find("a")->toNumber(), 1.5);
    QCOMPARE(r.value.find("b")->toArray().size(), std::size_t(3));
    QCOMPARE(r.value.find("c")->toString(), std::string("x\xC3\xA9\n"));
    QCOMPARE(r.value.find("d")->toNumber(), -0.002);
    // Order of members is kept.
    QCOMPARE(r.value.toObject()[2].first, std::string("c"));
    QCOMPARE(r.value.find("b")->location().line, 1);
    QCOMPARE(r.value.find("b")->location().column, 17); // the [ after {"a": 1.5, "b":
}

void TestJson::errors_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("truncated")
        << QByteArray("{\"a\": [1, 2")
        << "line 1, column 7: unexpected end of file: the list opened here is not closed with ']'";
    QTest::newRow("missing comma")
        << QByteArray("{\"a\": 1\n \"b\": 2}")
        << "line 2, column 2: expected ',' or '}' after the value of \"a\", found '\"b\": 2}'";
    QTest::newRow("NaN")
        << QByteArray("{\"a\": NaN}")
        << "line 1, column 7: 'NaN' is not a valid JSON number; values must be finite";
    QTest::newRow("huge")
        << QByteArray("[1e400]")
        << "line 1, column 2: number 1e400 is out of range (values must be finite)";
    QTest::newRow("duplicate") << QByteArray("{\"a\": 1, \"a\": 2}")
                               << "line 1, column 10: duplicate key \"a\"";
    QTest::newRow("single quotes") << QByteArray("{'a': 1}")
                                   << "line 1, column 2: keys must be in double quotes in JSON "
                                      "(use Import paper listing for Python-style text)";
    QTest::newRow("not utf8")
        << QByteArray("{\"a\": \"\xff\"}")
        << "line 1, column 8: the file is not valid UTF-8 (byte 0xFF at offset 7)";
    QTest::newRow("empty") << QByteArray("  \n") << "line 2, column 1: the file is empty";
    QTest::newRow("trailing")
        << QByteArray("{} x")
        << "line 1, column 4: unexpected text after the end of the document: 'x'";
    QTest::newRow("deep") << QByteArray(200, '[')
                          << "line 1, column 65: nesting is deeper than 64 levels";
    QTest::newRow("leading zero")
        << QByteArray("[01]")
        << "line 1, column 2: malformed number 01: leading zeros are not allowed";
}

void TestJson::errors() {
    QFETCH(QByteArray, text);
    QFETCH(QString, message);
    const auto r =
        json::parse(std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
    QVERIFY(!r);
    QCOMPARE(QString::fromStdString(r.error->toString()), message);
}

void TestJson::pythonLiterals() {
    const auto r =
        json::parse("[{'a': True, \"b\": None, 'c': (1, 2,), 'd': .5, 'e': +3,}, ] # comment",
                    json::Syntax::PythonLiteral);
    QVERIFY2(r, r.error ? r.error->toString().c_str() : "");
    const json::Value& o = r.value.toArray()[0];
    QCOMPARE(o.find("a")->toBool(), true);
    QVERIFY(o.find("b")->isNull());
    QCOMPARE(o.find("c")->toArray().size(), std::size_t(2));
    QCOMPARE(o.find("d")->toNumber(), 0.5);
    QCOMPARE(o.find("e")->toNumber(), 3.0);
    const auto bad = json::parse("[{'a': b}]", json::Syntax::PythonLiteral);
    QVERIFY(!bad);
    QCOMPARE(
        QString::fromStdString(bad.error->toString()),
        QStringLiteral(
            "line 1, column 8: 'b' is not a literal value (a listing may contain only numbers, "
            "strings, lists and dicts, not variables or code)"));
}

void TestJson::listingPrefixes() {
    std::string name;
    auto r = json::parseListing("task_list = [ {'task': 'wait'} ]", &name);
    QVERIFY(r);
    QCOMPARE(name, std::string("task_list"));
    r = json::parseListing("'task_list':[ {'task': 'wait'}, ],\n", &name);
    QVERIFY(r);
    QCOMPARE(name, std::string("task_list"));
    QVERIFY(r.value.isArray());
    r = json::parseListing("import os\nos.remove('x')", &name);
    QVERIFY(!r);
    r = json::parseListing("task_list = [1]\nprint(task_list)", &name);
    QVERIFY(!r);
    QVERIFY(r.error->message.find("no Python statements") != std::string::npos);
}

void TestJson::writerRoundTrip() {
    const std::string text =
        R"({"format": "x", "n": [1, 2.5, -0.001, 1e+100], "s": "a\"b\\c\td", "o": {"k": null}})";
    const auto r = json::parse(text);
    QVERIFY(r);
    const std::string out = json::write(r.value);
    const auto again = json::parse(out);
    QVERIFY(again);
    QVERIFY(again.value == r.value);
    QCOMPARE(json::write(again.value), out);
    QCOMPARE(json::writeCompact(json::Value(0.1 + 0.2)), std::string("0.30000000000000004"));
    QCOMPARE(json::writeCompact(json::Value(-0.0)), std::string("0"));
    QCOMPARE(json::writeCompact(json::Value(3.0)), std::string("3"));
}

void TestJson::mergeAndDiff() {
    auto base = json::parse(R"({"a": 1, "o": {"x": 1, "y": 2}, "l": [1, 2]})").value;
    const auto over = json::parse(R"({"o": {"y": 3}, "l": [5]})").value;
    json::Value merged = base;
    json::deepMerge(merged, over);
    QCOMPARE(merged.find("o")->find("x")->toNumber(), 1.0);
    QCOMPARE(merged.find("o")->find("y")->toNumber(), 3.0);
    QCOMPARE(merged.find("l")->toArray().size(), std::size_t(1)); // lists are replaced whole
    QVERIFY(json::diff(merged, base) == over);
}

QTEST_APPLESS_MAIN(TestJson)
#include "test_json.moc"
