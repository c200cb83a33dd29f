#pragma once

// The machine-specific parameters of one task (surface, grade, implement, soil class, …): the
// keys its task kind accepts beyond the table's columns, each with its unit, range and help.
// An empty field means "not set" (the machine's default applies). Every change is one undoable
// command; values the editor cannot show (a key the machine does not know) are listed and kept.

#include "machines/machine.h"
#include "plan/plan.h"

#include <QWidget>

#include <optional>
#include <vector>

class QFormLayout;
class QLabel;

namespace lpg::ui {

class PlanDocument;

class TaskParametersPanel : public QWidget {
    Q_OBJECT

public:
    explicit TaskParametersPanel(PlanDocument* document, QWidget* parent = nullptr);

    //! Shows task `index` (−1: none).
    void setTask(int index);
    int task() const { return task_; }

    //! The editor of `key` (a QLineEdit or QComboBox), or null.
    QWidget* editor(const QString& key) const;
    //! The last rejected input, empty if the last edit was accepted.
    QString errorText() const;
    //! Moves the focus to the first editor (false if there is none).
    bool focusFirstEditor();
    //! The help line of the focused field (hidden while no field has the focus).
    QString fieldHelpText() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Field {
        TaskParamSpec spec;
        QWidget* editor = nullptr;
    };
    void rebuild();
    void refreshValues();
    void numberEdited(const Field& field);
    void textEdited(const Field& field);
    void choiceActivated(const Field& field);
    //! Pushes the change of `key` (nullopt: remove the key, the default applies).
    void commit(const TaskParamSpec& spec, std::optional<TaskValue> value);
    void showError(const QString& text);

    PlanDocument* document_;
    int task_ = -1;
    std::string shownKind_; //!< the task kind the form was built for
    QLabel* title_;
    QLabel* help_;
    QWidget* formWidget_;
    QFormLayout* form_;
    QLabel* other_;
    QLabel* error_;
    QLabel* empty_;
    QLabel* fieldHelp_;
    std::vector<Field> fields_;
};

} // namespace lpg::ui
