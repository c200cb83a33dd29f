#pragma once

// The bundled example plans, discovered in the source tree's resources/examples: a test that
// runs "every example" takes its rows from here, so that a new example is tested without
// editing a list, and a table of per-example expectations must name exactly these examples.
// Qt only (lpg-cli's end-to-end tests use it too).

#include <QDir>
#include <QStringList>
#include <QtTest>

#include <string>

namespace lpgtest {

//! The bundled examples' directory in the source tree.
inline QString exampleDirectory() {
    return QStringLiteral(LPG_SOURCE_DIR "/resources/examples");
}

//! A bundled example's file in the source tree, by id ("material_handler_cycle").
inline std::string examplePath(const std::string& id) {
    return (exampleDirectory() + QLatin1Char('/')).toStdString() + id + ".lpg.json";
}

//! The ids of the bundled examples: every resources/examples/*.lpg.json, sorted by name.
inline QStringList exampleIds() {
    const QString suffix = QStringLiteral(".lpg.json");
    QStringList ids =
        QDir(exampleDirectory())
            .entryList(QStringList{QLatin1Char('*') + suffix}, QDir::Files, QDir::Name);
    for (QString& id : ids)
        id.chop(suffix.size());
    if (ids.isEmpty())
        qFatal("no example plans in %s", qPrintable(exampleDirectory()));
    return ids;
}

//! The rows of a test that holds a table of per-example expectations: every bundled example,
//! then every table entry that names no bundled example. The test fails on a row without an
//! entry (a new example) and on a row that is no example (a stale entry): neither is skipped.
inline QStringList exampleRows(const QStringList& tableIds) {
    QStringList rows = exampleIds();
    for (const QString& id : tableIds)
        if (!rows.contains(id))
            rows << id;
    return rows;
}

//! One data row per bundled example, named by its id, in the column "example" (QString).
inline void addExampleRows() {
    QTest::addColumn<QString>("example");
    for (const QString& id : exampleIds())
        QTest::newRow(qPrintable(id)) << id;
}

} // namespace lpgtest
