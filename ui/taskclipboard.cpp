#include "taskclipboard.h"

#include "core/messages.h"
#include "plan/planjson.h"
#include "plan/tasktsv.h"
#include "units.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <QCoreApplication>
#include <QMimeData>

namespace lpg::ui {

namespace {

// Translation context of the texts below (lupdate reads Q_DECLARE_TR_FUNCTIONS).
class Text {
    Q_DECLARE_TR_FUNCTIONS(TaskClipboard)
};

//! Canonical task name for a name, alias or label; empty if the machine has no such task.
std::string resolveTaskName(const QString& field, const Machine* machine) {
    if (!machine)
        return field.toStdString();
    const std::string s = field.toStdString();
    if (machine->findTaskKind(s))
        return s; // keeps an alias as written
    for (const TaskKind& k : machine->taskKinds())
        if (field.compare(toQString(k.label), Qt::CaseInsensitive) == 0 ||
            field.compare(taskKindLabel(k), Qt::CaseInsensitive) == 0)
            return std::string(k.name);
    return {};
}

} // namespace

QStringList tsvColumnNames() {
    QStringList out;
    for (std::string_view c : kTsvColumns)
        out << toQString(c);
    return out;
}

QString tasksToTsv(const std::vector<Task>& tasks) {
    return QString::fromStdString(formatTasksTsv(tasks));
}

QString tasksToJsonText(const std::vector<Task>& tasks) {
    json::Array list;
    for (const Task& t : tasks)
        list.push_back(taskToJson(t));
    return QString::fromStdString(json::write(json::Value(std::move(list))));
}

QMimeData* tasksToMimeData(const std::vector<Task>& tasks) {
    auto* data = new QMimeData;
    const QByteArray jsonText = tasksToJsonText(tasks).toUtf8();
    data->setData(QString::fromLatin1(kTasksMimeType), jsonText);
    data->setData(QStringLiteral("application/json"), jsonText);
    data->setText(tasksToTsv(tasks));
    return data;
}

ParsedTasks tasksFromTsv(const QString& text, const Machine* machine) {
    const TsvTasks tsv = parseTasksTsv(text.toStdString(), [machine](const std::string& field) {
        return resolveTaskName(QString::fromStdString(field), machine);
    });
    ParsedTasks out;
    out.tasks = tsv.tasks;
    for (const std::string& e : tsv.errors)
        out.errors << QString::fromStdString(e);
    return out;
}

ParsedTasks tasksFromJsonText(const QString& text) {
    ParsedTasks out;
    const QByteArray utf8 = text.toUtf8();
    const json::ParseResult r =
        json::parse(std::string_view(utf8.constData(), static_cast<std::size_t>(utf8.size())));
    if (!r) {
        out.errors << QString::fromStdString(r.error->toString());
        return out;
    }
    const json::Value* list = &r.value;
    if (list->isObject() && list->find("task_list"))
        list = list->find("task_list");
    Messages messages;
    if (list->isArray()) {
        int index = 0;
        for (const json::Value& v : list->toArray())
            out.tasks.push_back(taskFromJson(v, index++, messages));
    } else if (list->isObject()) {
        out.tasks.push_back(taskFromJson(*list, 0, messages));
    } else {
        out.errors << Text::tr("expected a list of tasks [{\"task\": …, \"params\": {…}}, …]");
    }
    for (const Message& m : messages.items())
        if (m.severity == Severity::Error)
            out.errors << QString::fromStdString(m.text);
    if (out.tasks.empty() && out.errors.isEmpty())
        out.errors << Text::tr("the list of tasks is empty");
    return out;
}

ParsedTasks tasksFromMimeData(const QMimeData* data, const Machine* machine) {
    if (!data)
        return {{}, {Text::tr("the clipboard is empty")}};
    if (data->hasFormat(QString::fromLatin1(kTasksMimeType)))
        return tasksFromJsonText(
            QString::fromUtf8(data->data(QString::fromLatin1(kTasksMimeType))));
    if (data->hasFormat(QStringLiteral("application/json")))
        return tasksFromJsonText(QString::fromUtf8(data->data(QStringLiteral("application/json"))));
    const QString text = data->text();
    const QString trimmed = text.trimmed();
    if (trimmed.startsWith(QLatin1Char('[')) || trimmed.startsWith(QLatin1Char('{')))
        return tasksFromJsonText(text);
    if (trimmed.isEmpty())
        return {{}, {Text::tr("the clipboard holds no text")}};
    return tasksFromTsv(text, machine);
}

} // namespace lpg::ui
