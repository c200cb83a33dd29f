#include "documentfiles.h"

#include "autosave.h"
#include "plandocument.h"
#include "preferences.h"

#include "core/messages.h"
#include "io/library.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QUndoStack>

namespace lpg::ui {

namespace {

constexpr char kPlanSuffix[] = ".lpg.json";

QString planFilter() {
    return DocumentFiles::tr("LPG plans (*.lpg.json);;JSON files (*.json);;All files (*)");
}

//! "cycle" for ".../cycle.lpg.json".
QString planStem(const QString& path) {
    QString name = QFileInfo(path).fileName();
    if (name.endsWith(QLatin1StringView(kPlanSuffix)))
        name.chop(static_cast<int>(sizeof(kPlanSuffix)) - 1);
    else if (name.endsWith(QLatin1StringView(".json")))
        name.chop(5);
    return name;
}

bool isExampleFile(const QString& path) {
    const QString dir = QString::fromStdString(io::dataDirectory());
    if (dir.isEmpty())
        return false;
    const QString examples = QFileInfo(dir + QStringLiteral("/examples")).canonicalFilePath();
    return !examples.isEmpty() && QFileInfo(path).canonicalPath() == examples;
}

} // namespace

DocumentFiles::DocumentFiles(PlanDocument* document, QWidget* window)
    : QObject(window)
    , document_(document)
    , window_(window) {}

QString DocumentFiles::examplePath(const QString& id) {
    return QString::fromStdString(io::examplePlanPath(id.toStdString()));
}

QString DocumentFiles::startDirectory() {
    const QString last = preferences::lastDirectory.get();
    return last.isEmpty() || !QFileInfo(last).isDir() ? QDir::homePath() : last;
}

QString DocumentFiles::fileStem() const {
    QString stem = planStem(document_->displayName());
    stem.remove(tr(" (example)"));
    return stem;
}

QString DocumentFiles::messagesText(const Messages& messages, int limit) {
    QStringList lines;
    int shown = 0;
    for (const Message& m : messages.items()) {
        if (m.severity != Severity::Error && m.severity != Severity::Warning)
            continue;
        if (shown++ == limit) {
            lines << tr("… and more");
            break;
        }
        lines << QStringLiteral("• %1").arg(QString::fromStdString(m.text));
    }
    return lines.join(QLatin1Char('\n'));
}

void DocumentFiles::showError(const QString& title, const QString& text) {
    QMessageBox::warning(window_, title, text);
}

bool DocumentFiles::loadFile(const QString& path, QString& error) {
    io::LoadedPlan loaded = io::loadPlanFile(path.toStdString(), document_->presets());
    if (!loaded.ok()) {
        error = tr("Could not open %1:\n\n%2")
                    .arg(QDir::toNativeSeparators(path), messagesText(loaded.messages));
        return false;
    }
    if (isExampleFile(path)) {
        document_->reset(std::move(loaded.plan), {}, tr("%1 (example)").arg(planStem(path)));
    } else {
        document_->reset(std::move(loaded.plan), QFileInfo(path).absoluteFilePath());
        addRecentFile(path);
    }
    emit statusMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool DocumentFiles::loadDefaultPlan(QString& error) {
    const QString id = QString::fromStdString(io::defaultExampleId());
    const QString path = examplePath(id);
    if (path.isEmpty()) {
        error = tr("The example plan %1 was not found: LPG's data directory (share/lpg) is "
                   "missing; set LPG_DATA_DIR.")
                    .arg(id);
        return false;
    }
    return loadFile(path, error);
}

bool DocumentFiles::saveFile(const QString& path, QString& error) {
    std::string why;
    if (!io::savePlanFile(path.toStdString(), document_->plan(), why)) {
        error = tr("Could not save %1:\n\n%2")
                    .arg(QDir::toNativeSeparators(path), QString::fromStdString(why));
        return false;
    }
    document_->setSaved(QFileInfo(path).absoluteFilePath());
    addRecentFile(path);
    emit statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool DocumentFiles::importListingFile(const QString& path, const QString& presetId,
                                      QString& error) {
    io::LoadedPlan loaded =
        io::importListingFile(path.toStdString(), presetId.toStdString(), document_->presets());
    if (!loaded.ok()) {
        error = tr("Could not import %1:\n\n%2")
                    .arg(QDir::toNativeSeparators(path), messagesText(loaded.messages));
        return false;
    }
    document_->reset(std::move(loaded.plan), {}, QFileInfo(path).completeBaseName());
    document_->undoStack()->resetClean(); // imported, not yet saved as a plan
    return true;
}

bool DocumentFiles::maybeSave() {
    if (document_->undoStack()->isClean())
        return true;
    const auto answer = QMessageBox::warning(
        window_, tr("Unsaved Changes"),
        tr("The plan %1 has unsaved changes. Save them?").arg(document_->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void DocumentFiles::newPlan() {
    if (!maybeSave())
        return;
    Plan plan;
    plan.name = tr("New plan").toStdString();
    plan.machine = document_->machineRef(); // stay on the machine the user works with
    document_->reset(std::move(plan), {});
}

bool DocumentFiles::openUntitled(const Plan& plan, const QString& displayName) {
    if (!maybeSave())
        return false;
    document_->reset(plan, {}, displayName);
    return true;
}

void DocumentFiles::open() {
    const QString path =
        QFileDialog::getOpenFileName(window_, tr("Open Plan"), startDirectory(), planFilter());
    if (!path.isEmpty())
        openFile(path);
}

bool DocumentFiles::openFile(const QString& path) {
    if (!maybeSave())
        return false;
    QString error;
    if (!loadFile(path, error)) {
        showError(tr("Open Plan"), error);
        return false;
    }
    return true;
}

bool DocumentFiles::save() {
    if (document_->filePath().isEmpty())
        return saveAs();
    QString error;
    if (!saveFile(document_->filePath(), error)) {
        showError(tr("Save Plan"), error);
        return false;
    }
    return true;
}

bool DocumentFiles::saveAs() {
    QString suggestion = document_->filePath();
    if (suggestion.isEmpty()) {
        QString stem = fileStem();
        if (stem.isEmpty() || stem == tr("Untitled"))
            stem = QStringLiteral("plan");
        suggestion = QDir(startDirectory()).filePath(stem + QLatin1StringView(kPlanSuffix));
    }
    QString path =
        QFileDialog::getSaveFileName(window_, tr("Save Plan As"), suggestion, planFilter());
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QLatin1StringView(".json")))
        path += QLatin1StringView(kPlanSuffix);
    QString error;
    if (!saveFile(path, error)) {
        showError(tr("Save Plan"), error);
        return false;
    }
    return true;
}

void DocumentFiles::importListing() {
    if (!maybeSave())
        return;
    QString dir = startDirectory();
    const QString listings =
        QString::fromStdString(io::dataDirectory()) + QStringLiteral("/listings");
    if (preferences::lastDirectory.get().isEmpty() && QFileInfo(listings).isDir())
        dir = listings;
    const QString path = QFileDialog::getOpenFileName(
        window_, tr("Import Paper Listing"), dir,
        tr("Paper listings (task_list = [...]) (*.txt *.py);;All files (*)"));
    if (path.isEmpty())
        return;
    QStringList items;
    QStringList ids;
    int current = 0;
    for (const std::string& id : document_->presets().ids()) {
        const auto m = document_->presets().find(id);
        if (document_->machineRef().preset == id)
            current = static_cast<int>(ids.size());
        ids << QString::fromStdString(id);
        items << tr("%1 — %2").arg(QString::fromStdString(id), QString::fromStdString(m->name));
    }
    if (ids.isEmpty()) {
        showError(tr("Import Paper Listing"), tr("No machine presets were found."));
        return;
    }
    bool ok = false;
    const QString choice =
        QInputDialog::getItem(window_, tr("Import Paper Listing"),
                              tr("The listing gives only the tasks. Machine to run them on:"),
                              items, current, false, &ok);
    if (!ok)
        return;
    QString error;
    if (!importListingFile(path, ids[static_cast<int>(items.indexOf(choice))], error))
        showError(tr("Import Paper Listing"), error);
}

void DocumentFiles::fillRecentMenu(QMenu* menu) {
    menu->clear();
    const QStringList files = preferences::recentFiles.get();
    for (const QString& f : files) {
        QAction* a = menu->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); });
        a->setToolTip(QDir::toNativeSeparators(f));
        a->setStatusTip(QDir::toNativeSeparators(f));
    }
    if (files.isEmpty()) {
        menu->addAction(tr("(no recent plans)"))->setEnabled(false);
        return;
    }
    menu->addSeparator();
    menu->addAction(tr("Clear List"), this, [] { preferences::recentFiles.clear(); });
}

void DocumentFiles::fillExamplesMenu(QMenu* menu) {
    menu->clear();
    for (const std::string& p : io::examplePlanPaths()) {
        const QString path = QString::fromStdString(p);
        const io::LoadedPlan loaded = io::loadPlanFile(p, document_->presets());
        const QString name = loaded.ok() && !loaded.plan.name.empty()
                                 ? QString::fromStdString(loaded.plan.name)
                                 : planStem(path);
        QAction* a = menu->addAction(name, this, [this, path] { openFile(path); });
        a->setStatusTip(planStem(path));
        a->setToolTip(planStem(path));
    }
    if (menu->isEmpty())
        menu->addAction(tr("(no examples found)"))->setEnabled(false);
}

bool DocumentFiles::startAutosave(const QString& directory, int intervalMs) {
    delete autosave_;
    autosave_ = new Autosave(document_, directory, this);
    bool restored = false;
    if (autosave_->recoveryAvailable()) {
        const QString file = autosave_->recoveredFilePath();
        const QString name =
            file.isEmpty() ? autosave_->recoveredName() : QDir::toNativeSeparators(file);
        const auto answer = QMessageBox::question(
            window_, tr("Restore Unsaved Plan"),
            tr("LPG did not exit cleanly last time. The plan %1 had unsaved changes; they were "
               "autosaved at %2.\n\nRestore them?")
                .arg(name.isEmpty() ? tr("(untitled)") : name, autosave_->recoveredTime()),
            QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
        if (answer == QMessageBox::Yes) {
            io::LoadedPlan loaded =
                io::loadPlanFile(autosave_->autosavePath().toStdString(), document_->presets());
            if (loaded.ok()) {
                // The restored plan belongs to its file (Save writes there) but is not saved.
                document_->reset(std::move(loaded.plan), file, autosave_->recoveredName());
                document_->undoStack()->resetClean();
                emit statusMessage(tr("Restored the autosaved plan %1").arg(name), 6000);
                restored = true;
            } else {
                QMessageBox::warning(
                    window_, tr("Restore Unsaved Plan"),
                    tr("The autosave could not be read:\n\n%1").arg(messagesText(loaded.messages)));
            }
        }
        if (!restored)
            autosave_->discard();
    }
    autosave_->start(intervalMs);
    return restored;
}

void DocumentFiles::markCleanExit() {
    if (autosave_)
        autosave_->markCleanExit();
}

} // namespace lpg::ui
