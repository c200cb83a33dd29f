#include "autosave.h"

#include "plandocument.h"

#include "io/files.h"
#include "io/library.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QUndoStack>

namespace lpg::ui {

Autosave::Autosave(PlanDocument* document, QString directory, QObject* parent)
    : QObject(parent)
    , document_(document)
    , directory_(directory.isEmpty() ? defaultDirectory() : std::move(directory)) {
    timer_.setTimerType(Qt::VeryCoarseTimer);
    connect(&timer_, &QTimer::timeout, this, [this] { saveNow(); });
}

QString Autosave::defaultDirectory() {
    QString base = qEnvironmentVariable("XDG_STATE_HOME");
    if (base.isEmpty())
        base = QDir::homePath() + QStringLiteral("/.local/state");
    return base + QStringLiteral("/lpg");
}

QString Autosave::autosavePath() const {
    return QDir(directory_).filePath(QStringLiteral("autosave.lpg.json"));
}

QString Autosave::markerPath() const {
    return QDir(directory_).filePath(QStringLiteral("clean-exit"));
}

QString Autosave::metaPath() const {
    return QDir(directory_).filePath(QStringLiteral("autosave-info.json"));
}

bool Autosave::recoveryAvailable() const {
    return QFileInfo::exists(autosavePath()) && !QFileInfo::exists(markerPath());
}

namespace {
QString metaValue(const QString& path, const QString& key) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object().value(key).toString();
}
} // namespace

QString Autosave::recoveredFilePath() const {
    return metaValue(metaPath(), QStringLiteral("file"));
}

QString Autosave::recoveredName() const {
    return metaValue(metaPath(), QStringLiteral("name"));
}

QString Autosave::recoveredTime() const {
    return QLocale().toString(QFileInfo(autosavePath()).lastModified(), QLocale::ShortFormat);
}

void Autosave::start(int intervalMs) {
    QDir().mkpath(directory_);
    QFile::remove(markerPath());
    savedGeneration_ = document_->generation();
    // A save (or a document replaced after its changes were discarded) makes the autosave
    // obsolete.
    disconnect(document_->undoStack(), &QUndoStack::cleanChanged, this, nullptr);
    connect(document_->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (clean)
            discard();
    });
    timer_.start(intervalMs);
}

bool Autosave::saveNow() {
    // Unsaved (the undo stack away from its clean state) and changed since the last autosave:
    // the generation also counts edits merged into one undo command.
    if (document_->undoStack()->isClean() || document_->generation() == savedGeneration_)
        return false;
    QDir().mkpath(directory_);
    std::string error;
    // Atomic, like every write: a crash during the autosave leaves the previous autosave.
    if (!io::savePlanFile(autosavePath().toStdString(), document_->plan(), error))
        return false;
    QJsonObject meta;
    meta.insert(QStringLiteral("file"), document_->filePath());
    meta.insert(QStringLiteral("name"), document_->displayName());
    io::writeFileAtomically(metaPath().toStdString(), QJsonDocument(meta).toJson().toStdString(),
                            error);
    savedGeneration_ = document_->generation();
    return true;
}

void Autosave::discard() {
    QFile::remove(autosavePath());
    QFile::remove(metaPath());
    savedGeneration_ = document_->generation();
}

void Autosave::markCleanExit() {
    timer_.stop();
    discard();
    QDir().mkpath(directory_);
    std::string error;
    io::writeFileAtomically(markerPath().toStdString(),
                            QDateTime::currentDateTime().toString(Qt::ISODate).toStdString() + "\n",
                            error);
}

} // namespace lpg::ui
