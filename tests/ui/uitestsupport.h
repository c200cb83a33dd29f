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
