#pragma once

// Autosave and crash recovery: while a document has unsaved changes it is written every 30 s to
// the user's state directory ($XDG_STATE_HOME/lpg, usually ~/.local/state/lpg). A clean exit
// removes the autosave and leaves a clean-exit marker; an autosave without that marker at the
// next start means LPG did not exit cleanly, and the main window offers to restore it.

#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>

namespace lpg::ui {

class PlanDocument;

class Autosave : public QObject {
    Q_OBJECT

public:
    //! `directory` empty: defaultDirectory().
    explicit Autosave(PlanDocument* document, QString directory = {}, QObject* parent = nullptr);

    //! $XDG_STATE_HOME/lpg, else ~/.local/state/lpg.
    static QString defaultDirectory();
    QString directory() const { return directory_; }
    QString autosavePath() const;

    //! An autosave from a session that did not exit cleanly.
    bool recoveryAvailable() const;
    //! The file the autosaved plan belonged to ("" if it was never saved) and when it was written.
    QString recoveredFilePath() const;
    QString recoveredTime() const;
    //! The display name of the autosaved plan (an example's: "<id> (example)").
    QString recoveredName() const;

    //! Marks this session as running (removes the clean-exit marker) and starts the timer;
    //! from now on a save of the document removes the autosave.
    void start(int intervalMs = 30000);
    //! Writes the autosave now if the document has unsaved changes since the last one.
    bool saveNow();
    //! Removes the autosave (after a restore was declined or the document was saved).
    void discard();
    //! A clean exit: no autosave, the clean-exit marker written.
    void markCleanExit();

private:
    QString markerPath() const;
    QString metaPath() const;

    PlanDocument* document_;
    QString directory_;
    QTimer timer_;
    std::uint64_t savedGeneration_ = 0; //!< document generation of the last autosave (or start)
};

} // namespace lpg::ui
