#include "taskparameterspanel.h"

#include "plandocument.h"
#include "settaskcommand.h"
#include "units.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {

QString paramHelp(const TaskParamSpec& spec) {
    return QCoreApplication::translate("TaskParamHelp", std::string(spec.help).c_str());
}

//! "between −100 and 100 %", "above 0 m", "at least 0" …
QString rangeText(const TaskParamSpec& s) {
    const QString unit = unitText(s.unit);
    const bool lo = std::isfinite(s.min);
    const bool hi = std::isfinite(s.max);
    if (lo && hi && !s.min_open)
        return TaskParametersPanel::tr("between %1 and %2")
            .arg(formatQuantity(s.min, unit), formatQuantity(s.max, unit));
    if (lo && hi)
        return TaskParametersPanel::tr("above %1 and at most %2")
            .arg(formatQuantity(s.min, unit), formatQuantity(s.max, unit));
    if (lo)
        return s.min_open ? TaskParametersPanel::tr("above %1").arg(formatQuantity(s.min, unit))
                          : TaskParametersPanel::tr("at least %1").arg(formatQuantity(s.min, unit));
    if (hi)
        return TaskParametersPanel::tr("at most %1").arg(formatQuantity(s.max, unit));
    return TaskParametersPanel::tr("a finite number");
}

bool inRange(const TaskParamSpec& s, double v) {
    if (!std::isfinite(v) || v > s.max)
        return false;
    return s.min_open ? v > s.min : v >= s.min;
}

QString valueText(const TaskValue& v) {
    if (const double* d = std::get_if<double>(&v))
        return formatNumber(*d, 12);
    if (const bool* b = std::get_if<bool>(&v))
        return *b ? QStringLiteral("true") : QStringLiteral("false");
    return QString::fromStdString(std::get<std::string>(v));
}

} // namespace

TaskParametersPanel::TaskParametersPanel(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , title_(new QLabel(this))
    , help_(new QLabel(this))
    , formWidget_(new QWidget(this))
    , form_(new QFormLayout(formWidget_))
    , other_(new QLabel(this))
    , error_(new QLabel(this))
    , empty_(new QLabel(this))
    , fieldHelp_(new QLabel(this)) {
    auto* layout = new QVBoxLayout(this);
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    for (QLabel* l : {help_, other_, error_, empty_, fieldHelp_}) {
        l->setWordWrap(true);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    error_->setObjectName(QStringLiteral("TaskParameterError"));
    error_->setStyleSheet(QStringLiteral("color: #c0392b;"));
    empty_->setAlignment(Qt::AlignCenter);
    empty_->setEnabled(false); // greyed, like an empty view's placeholder
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    layout->addWidget(title_);
    layout->addWidget(help_);
    layout->addWidget(formWidget_);
    fieldHelp_->setObjectName(QStringLiteral("TaskParameterHelp"));
    fieldHelp_->setTextFormat(Qt::RichText);
    fieldHelp_->hide();
    layout->addWidget(fieldHelp_);
    layout->addWidget(other_);
    layout->addWidget(error_);
    layout->addWidget(empty_);
    layout->addStretch(1);

    connect(document_, &PlanDocument::taskChanged, this, [this](int index) {
        if (index == task_)
            rebuild();
    });
    auto revalidate = [this] { setTask(task_ < document_->taskCount() ? task_ : -1); };
    connect(document_, &PlanDocument::planReset, this, [this] { setTask(-1); });
    connect(document_, &PlanDocument::tasksRemoved, this, revalidate);
    connect(document_, &PlanDocument::tasksInserted, this, revalidate);
    connect(document_, &PlanDocument::taskMoved, this, revalidate);
    connect(document_, &PlanDocument::machineChanged, this, [this] {
        shownKind_.clear(); // the machine's task kinds may differ
        rebuild();
    });
    rebuild();
}

bool TaskParametersPanel::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::FocusIn)
        for (const Field& f : fields_)
            if (f.editor == watched) {
                const QString unit = unitText(f.spec.unit);
                fieldHelp_->setText(
                    QStringLiteral("<b>%1</b>%2: %3")
                        .arg(f.editor->objectName(),
                             unit.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(unit),
                             paramHelp(f.spec).toHtmlEscaped()));
                fieldHelp_->show();
            }
    return QWidget::eventFilter(watched, event);
}

void TaskParametersPanel::setTask(int index) {
    task_ = index >= 0 && index < document_->taskCount() ? index : -1;
    error_->clear();
    error_->hide();
    rebuild();
}

QWidget* TaskParametersPanel::editor(const QString& key) const {
    for (const Field& f : fields_)
        if (toQString(f.spec.key) == key)
            return f.editor;
    return nullptr;
}

QString TaskParametersPanel::errorText() const {
    return error_->isHidden() ? QString() : error_->text();
}

QString TaskParametersPanel::fieldHelpText() const {
    return fieldHelp_->isHidden() ? QString() : fieldHelp_->text();
}

bool TaskParametersPanel::focusFirstEditor() {
    if (fields_.empty())
        return false;
    fields_.front().editor->setFocus(Qt::ShortcutFocusReason);
    return true;
}

void TaskParametersPanel::rebuild() {
    const Machine* machine = document_->machine();
    const Task* task = task_ >= 0 ? &document_->task(task_) : nullptr;
    const TaskKind* kind = task && machine ? machine->findTaskKind(task->name) : nullptr;
    const std::string kindName = kind ? std::string(kind->name) : std::string();
    if (kindName != shownKind_ || fields_.empty() != (!kind || kind->params.empty())) {
        // A new form for another task kind. The old editors are disconnected first: removing a
        // focused line edit would report its editing as finished.
        for (const Field& f : fields_)
            disconnect(f.editor, nullptr, this, nullptr);
        fields_.clear();
        while (form_->rowCount() > 0)
            form_->removeRow(0);
        shownKind_ = kindName;
        fieldHelp_->hide();
        if (kind) {
            for (const TaskParamSpec& spec : kind->params) {
                Field field{spec, nullptr};
                const std::size_t index = fields_.size(); // the slot this field will take
                const QString key = toQString(spec.key);
                QWidget* row = nullptr;
                if (spec.type == TaskParamType::Number ||
                    (spec.type == TaskParamType::String && spec.choices.empty())) {
                    auto* edit = new QLineEdit;
                    edit->setPlaceholderText(tr("default"));
                    edit->setClearButtonEnabled(true);
                    field.editor = edit;
                    const bool number = spec.type == TaskParamType::Number;
                    connect(edit, &QLineEdit::editingFinished, this, [this, number, index] {
                        number ? numberEdited(fields_[index]) : textEdited(fields_[index]);
                    });
                    const QString unit = unitText(spec.unit);
                    if (!unit.isEmpty()) {
                        auto* box = new QWidget;
                        auto* h = new QHBoxLayout(box);
                        h->setContentsMargins(0, 0, 0, 0);
                        h->addWidget(edit, 1);
                        h->addWidget(new QLabel(unit));
                        row = box;
                    } else {
                        row = edit;
                    }
                } else {
                    auto* combo = new QComboBox;
                    field.editor = combo;
                    connect(combo, &QComboBox::activated, this,
                            [this, index] { choiceActivated(fields_[index]); });
                    row = combo;
                }
                field.editor->setObjectName(key);
                const QString help = paramHelp(spec);
                field.editor->setToolTip(help);
                field.editor->setWhatsThis(help);
                field.editor->setAccessibleName(key);
                field.editor->installEventFilter(this); // focus → its help below the form
                auto* label = new QLabel(key + QLatin1Char(':'));
                label->setToolTip(help);
                label->setBuddy(field.editor);
                form_->addRow(label, row);
                fields_.push_back(field);
            }
        }
    }

    // Texts of the current state.
    if (!task) {
        title_->hide();
        help_->hide();
        empty_->setText(document_->taskCount() == 0
                            ? tr("The plan has no tasks yet.")
                            : tr("Select a task in the plan to see its parameters."));
    } else {
        title_->show();
        help_->show();
        title_->setText(tr("Task %1 · %2")
                            .arg(task_ + 1)
                            .arg(kind ? taskKindLabel(*kind) : QString::fromStdString(task->name)));
        if (!kind)
            help_->setText(tr("The machine has no task \"%1\"; its keys are kept as they are.")
                               .arg(QString::fromStdString(task->name)));
        else
            help_->setText(taskKindHelp(*kind));
        empty_->setText(kind && kind->params.empty()
                            ? tr("This task has no machine-specific parameters; duration, values, "
                                 "velocity, ramp and load are edited in the plan table.")
                            : QString());
    }
    empty_->setVisible(!empty_->text().isEmpty());
    formWidget_->setVisible(!fields_.empty());
    refreshValues();
}

void TaskParametersPanel::refreshValues() {
    const Task* task = task_ >= 0 ? &document_->task(task_) : nullptr;
    for (const Field& f : fields_) {
        const TaskValue* v = task ? task->findExtra(f.spec.key) : nullptr;
        if (auto* edit = qobject_cast<QLineEdit*>(f.editor)) {
            const QString text = v ? valueText(*v) : QString();
            if (edit->text() != text)
                edit->setText(text);
        } else if (auto* combo = qobject_cast<QComboBox*>(f.editor)) {
            const QSignalBlocker block(combo);
            combo->clear();
            combo->addItem(tr("(default)"));
            if (f.spec.type == TaskParamType::Bool) {
                combo->addItem(tr("yes"), true);
                combo->addItem(tr("no"), false);
            } else {
                for (std::string_view c : f.spec.choices)
                    combo->addItem(toQString(c), toQString(c));
            }
            int current = 0;
            if (v) {
                const QVariant data = std::holds_alternative<bool>(*v)
                                          ? QVariant(std::get<bool>(*v))
                                          : QVariant(valueText(*v));
                current = combo->findData(data);
                if (current < 0) {
                    // A value outside the choices (the plan check names it): shown, not lost.
                    combo->addItem(tr("%1 (not allowed)").arg(valueText(*v)), data);
                    current = combo->count() - 1;
                }
            }
            combo->setCurrentIndex(current);
        }
    }
    // Keys of the task that no field shows: context angles of paper listings, unknown keys.
    QStringList others;
    if (task)
        for (const TaskParam& p : task->extra) {
            bool shown = false;
            for (const Field& f : fields_)
                shown = shown || f.spec.key == p.key;
            if (!shown)
                others << QStringLiteral("%1 = %2").arg(QString::fromStdString(p.key),
                                                        valueText(p.value));
        }
    other_->setText(others.isEmpty()
                        ? QString()
                        : tr("Other keys of this task in the plan file, kept as they are: %1")
                              .arg(others.join(QStringLiteral(", "))));
    other_->setVisible(!others.isEmpty());
}

void TaskParametersPanel::numberEdited(const Field& f) {
    auto* edit = static_cast<QLineEdit*>(f.editor);
    const QString text = edit->text().trimmed();
    if (text.isEmpty()) {
        commit(f.spec, std::nullopt);
        return;
    }
    bool ok = false;
    double v = locale().toDouble(text, &ok);
    if (!ok)
        v = QLocale::c().toDouble(text, &ok); // "0.5" in a German UI as well
    const QString key = toQString(f.spec.key);
    if (!ok) {
        showError(tr("Task %1, %2: \"%3\" is not a number; enter a number %4, or nothing for the "
                     "default.")
                      .arg(task_ + 1)
                      .arg(key, text, rangeText(f.spec)));
        refreshValues();
        return;
    }
    if (!inRange(f.spec, v)) {
        showError(tr("Task %1, %2: %3 is out of range; it must be %4.")
                      .arg(task_ + 1)
                      .arg(key, formatQuantity(v, unitText(f.spec.unit)), rangeText(f.spec)));
        refreshValues();
        return;
    }
    commit(f.spec, TaskValue(v));
}

void TaskParametersPanel::textEdited(const Field& f) {
    const QString text = static_cast<QLineEdit*>(f.editor)->text().trimmed();
    commit(f.spec, text.isEmpty() ? std::nullopt : std::optional<TaskValue>(text.toStdString()));
}

void TaskParametersPanel::choiceActivated(const Field& f) {
    const QVariant data = static_cast<QComboBox*>(f.editor)->currentData();
    if (!data.isValid())
        commit(f.spec, std::nullopt);
    else if (f.spec.type == TaskParamType::Bool)
        commit(f.spec, TaskValue(data.toBool()));
    else
        commit(f.spec, TaskValue(data.toString().toStdString()));
}

void TaskParametersPanel::commit(const TaskParamSpec& spec, std::optional<TaskValue> value) {
    if (task_ < 0)
        return;
    error_->clear();
    error_->hide();
    Task t = document_->task(task_);
    auto it = std::find_if(t.extra.begin(), t.extra.end(),
                           [&](const TaskParam& p) { return p.key == spec.key; });
    if (value) {
        if (it != t.extra.end()) {
            if (it->value == *value)
                return;
            it->value = *value;
        } else {
            t.extra.push_back({std::string(spec.key), *value});
        }
    } else {
        if (it == t.extra.end())
            return;
        t.extra.erase(it);
    }
    auto* command = new SetTaskCommand(document_, task_, std::move(t), TaskField::Whole);
    command->setText(tr("Change %1 of task %2").arg(toQString(spec.key)).arg(task_ + 1));
    document_->undoStack()->push(command);
}

void TaskParametersPanel::showError(const QString& text) {
    error_->setText(text);
    error_->show();
}

} // namespace lpg::ui
