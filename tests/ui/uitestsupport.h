#pragma once

// Shared helpers of the UI tests: the presets of the build tree, loading an example into a
// document, and settings that do not touch the user's.

#include "modeltest.h"
#include "plandocument.h"

#include "core/messages.h"
#include "io/library.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include <memory>

namespace lpg::ui::test {

//! True if `widget`'s (first) toolbar hides actions behind its overflow chevron.
inline bool toolBarOverflows(const QWidget* widget) {
    const auto* bar = widget->findChild<QToolBar*>();
    const auto* chevron =
        bar ? bar->findChild<QToolButton*>(QStringLiteral("qt_toolbar_ext_button")) : nullptr;
    return !bar || (chevron && !chevron->isHidden());
}

//! build/…/screenshots (created): where the UI tests write the README's screenshots.
inline QString screenshotDir() {
    const QString dir = QStringLiteral(LPG_BINARY_DIR "/screenshots");
    QDir().mkpath(dir);
    return dir;
}

inline void isolateSettings() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("LPG-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("LPG-tests"));
}

//! The presets of the build tree, loaded once (the model tests' loader).
inline std::shared_ptr<const PresetCatalog> presets() {
    return lpgtest::sharedPresets();
}

inline QString examplePath(const char* id) {
    return QString::fromStdString(io::examplePlanPath(id));
}

//! Loads an example into the document and waits for its computation.
inline bool loadExample(PlanDocument& doc, const char* id) {
    io::LoadedPlan l = io::loadPlanFile(io::examplePlanPath(id), doc.presets());
    if (!l.ok())
        return false;
    doc.reset(std::move(l.plan), {});
    return doc.waitForComputation();
}

//! Loads the material handler with the plan keys `keys` added (`"compare": [...]`) and waits
//! for a computation without errors.
inline bool loadWithPowertrain(PlanDocument& doc, const QString& keys) {
    QFile f(examplePath("material_handler_cycle"));
    if (!f.open(QIODevice::ReadOnly))
        return false;
    QString text = QString::fromUtf8(f.readAll());
    text.insert(text.indexOf(QLatin1Char('{')) + 1, keys + QLatin1Char(','));
    io::LoadedPlan l = io::parsePlanText(text.toStdString(), "test", doc.presets());
    if (!l.ok())
        return false;
    doc.reset(std::move(l.plan), {}, QStringLiteral("material_handler_cycle"));
    return doc.waitForComputation() && doc.computation()->ok();
}

//! Answers the next message box with `button` once it is shown; records its text.
inline void answerNextMessageBox(QMessageBox::StandardButton button, QString* text) {
    QTimer::singleShot(0, [button, text] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) {
            answerNextMessageBox(button, text); // not shown yet
            return;
        }
        if (text)
            *text = box->text();
        box->button(button)->click();
    });
}

} // namespace lpg::ui::test
