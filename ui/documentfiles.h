#pragma once

// The plan document's files: open, save, save as, import of a paper listing, the recent files
// and the bundled examples, the unsaved-changes prompt, and autosave with its restore after a
// crash. The main window puts these into its File menu and its close event.
//
// Two layers, as in the main window: loadFile/saveFile/importListingFile do the work and report
// problems as text (tests call them); open/save/saveAs/importListing ask the user and show the
// problems in dialogs.

#include "plan/plan.h"

#include <QObject>
#include <QString>

class QMenu;
class QWidget;

namespace lpg {
class Messages;
}

namespace lpg::ui {

class Autosave;
class PlanDocument;

class DocumentFiles : public QObject {
    Q_OBJECT

public:
    //! `window` is the parent of the dialogs.
    DocumentFiles(PlanDocument* document, QWidget* window);

    // --- work without dialogs (false + a message naming the file and the problem) ---------
    //! Reads a plan; on failure the current document stays as it is. An example (a file in
    //! the data directory's examples/) opens as an untitled copy, so Save never overwrites it.
    bool loadFile(const QString& path, QString& error);
    //! The bundled default example (io::defaultExampleId()).
    bool loadDefaultPlan(QString& error);
    bool saveFile(const QString& path, QString& error);
    bool importListingFile(const QString& path, const QString& presetId, QString& error);

    //! Path of the example plan an id names (an example's file name without .lpg.json), or "".
    static QString examplePath(const QString& id);
    //! The directory file dialogs start in: the last one used, else the home directory.
    static QString startDirectory();
    //! The plan's name as a file name without suffix: the file's, an example's id, else the
    //! display name ("plan.lpg.json" → "plan").
    QString fileStem() const;
    //! The error and warning texts of `messages`, one bullet a line, at most `limit`.
    static QString messagesText(const Messages& messages, int limit = 25);

    // --- the File menu's lists ---------------------------------------------------------------
    //! Fills File → Open Recent (call it when the menu is about to show).
    void fillRecentMenu(QMenu* menu);
    //! Fills File → Examples with the bundled examples under their plan names.
    void fillExamplesMenu(QMenu* menu);

    // --- autosave and recovery --------------------------------------------------------------
    //! Starts autosaving unsaved changes every `intervalMs` to `directory` (default: the
    //! user's state directory). If the last session did not exit cleanly and left an autosave,
    //! first asks whether to restore it. Returns true if the autosave was restored.
    bool startAutosave(const QString& directory = {}, int intervalMs = 30000);
    //! Null until startAutosave().
    Autosave* autosave() const { return autosave_; }
    //! A clean exit (after maybeSave() said go on): no autosave is left behind.
    void markCleanExit();

public slots:
    // --- menu actions (ask, and show errors in dialogs) ------------------------------------
    void newPlan();
    //! Opens `plan` as an untitled document named `displayName` (after asking to save the
    //! current one): an ensemble variant, a copy.
    bool openUntitled(const Plan& plan, const QString& displayName);
    void open();
    //! Opens a file after asking about unsaved changes; shows errors in a dialog.
    bool openFile(const QString& path);
    bool save();
    bool saveAs();
    void importListing();
    //! Save / Discard / Cancel when the plan has unsaved changes. True = go on.
    bool maybeSave();

signals:
    //! A line for the status bar, shown for `timeoutMs`.
    void statusMessage(const QString& text, int timeoutMs);

private:
    void showError(const QString& title, const QString& text);

    PlanDocument* document_;
    QWidget* window_;
    Autosave* autosave_ = nullptr;
};

} // namespace lpg::ui
