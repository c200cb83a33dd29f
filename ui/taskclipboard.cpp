#include "taskclipboard.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "plan/planjson.h"
#include "units.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <QCoreApplication>
#include <QMimeData>

#include <cmath>

namespace lpg::ui {

namespace {

// Translation context of the texts below (lupdate reads Q_DECLARE_TR_FUNCTIONS).
class Text {
    Q_DECLARE_TR_FUNCTIONS(TaskClipboard)
};

QString number(const std::optional<double>& v) {
    if (!v || !std::isfinite(*v))
        return {};
    return QString::fromStdString(lpg::formatNumber(*v)); // C locale, shortest round trip
}

//! C-locale number; a lone decimal comma (German spreadsheets) is accepted too.
std::optional<double> parseNumber(QString text, bool& ok) {
    text = text.trimmed();
    ok = true;
    if (text.isEmpty())
        return std::nullopt;
    if (!text.contains(QLatin1Char('.')) && text.count(QLatin1Char(',')) == 1)
        text.replace(QLatin1Char(','), QLatin1Char('.'));
    bool parsed = false;
    const double v = text.toDouble(&parsed); // QString::toDouble is always C locale
    if (!parsed || !std::isfinite(v)) {
        ok = false;
        return std::nullopt;
    }
    return v;
}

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
    return {
        QStringLiteral("task"),      QStringLiteral("time_ini"),  QStringLiteral("duration"),
        QStringLiteral("value_ini"), QStringLiteral("value_fin"), QStringLiteral("velocity_max"),
        QStringLiteral("ramp %"),    QStringLiteral("load"),      QStringLiteral("task_repeats")};
}

QString tasksToTsv(const std::vector<Task>& tasks) {
    QString out;
    for (const Task& t : tasks) {
        QString start;
        switch (t.start) {
        case StartMode::Append:
            start = QStringLiteral("append");
            break;
        case StartMode::Simultaneous:
            start = QStringLiteral("simultan");
            break;
        case StartMode::Absolute:
            start = number(t.time_ini_s);
            break;
        }
        const QStringList fields = {QString::fromStdString(t.name),
                                    start,
                                    number(t.duration_s),
                                    number(t.value_ini),
                                    number(t.value_fin),
                                    number(t.velocity_max),
                                    number(t.ramp),
                                    number(t.load_kg),
                                    QString::number(t.repeats)};
        out += fields.join(QLatin1Char('\t'));
        out += QLatin1Char('\n');
    }
    return out;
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
    ParsedTasks out;
    const QStringList lines = text.split(QLatin1Char('\n'));
    const QStringList columns = tsvColumnNames();
    for (int li = 0; li < lines.size(); ++li) {
        QString line = lines[li];
        if (line.endsWith(QLatin1Char('\r')))
            line.chop(1);
        if (line.trimmed().isEmpty())
            continue;
        const QStringList f = line.split(QLatin1Char('\t'));
        const QString lineNo = QString::number(li + 1);
        if (li == 0 && f.front().trimmed() == columns.front())
            continue; // a header row copied along from a spreadsheet
        if (f.size() > columns.size()) {
            out.errors << Text::tr("line %1: %2 columns, but a task row has at most %3 (%4)")
                              .arg(lineNo)
                              .arg(f.size())
                              .arg(columns.size())
                              .arg(columns.join(QStringLiteral(", ")));
            continue;
        }
        Task t;
        const QString nameField = f[0].trimmed();
        t.name = resolveTaskName(nameField, machine);
        if (t.name.empty()) {
            out.errors
                << Text::tr("line %1: \"%2\" is not a task of this machine").arg(lineNo, nameField);
            continue;
        }
        auto field = [&](int i) { return i < f.size() ? f[i].trimmed() : QString(); };
        auto num = [&](int i, std::optional<double>& slot) {
            bool ok = true;
            slot = parseNumber(field(i), ok);
            if (!ok)
                out.errors << Text::tr("line %1, column %2 (%3): \"%4\" is not a number")
                                  .arg(lineNo)
                                  .arg(i + 1)
                                  .arg(columns[i], field(i));
        };
        const QString start = field(1);
        if (start.isEmpty() || start == QLatin1StringView("append")) {
            t.start = StartMode::Append;
        } else if (start == QLatin1StringView("simultan") ||
                   start == QLatin1StringView("simultaneous")) {
            t.start = StartMode::Simultaneous;
        } else {
            bool ok = true;
            const auto v = parseNumber(start, ok);
            if (!ok || !v)
                out.errors << Text::tr("line %1, column 2 (time_ini): \"%2\" is not a start time, "
                                       "\"append\" or \"simultan\"")
                                  .arg(lineNo, start);
            t.start = StartMode::Absolute;
            t.time_ini_s = v.value_or(0);
        }
        num(2, t.duration_s);
        num(3, t.value_ini);
        num(4, t.value_fin);
        num(5, t.velocity_max);
        num(6, t.ramp);
        num(7, t.load_kg);
        std::optional<double> repeats;
        num(8, repeats);
        if (repeats) {
            if (*repeats < 1 || *repeats != std::floor(*repeats) || *repeats > 1e6)
                out.errors << Text::tr(
                                  "line %1, column 9 (task_repeats): must be a whole number ≥ 1, "
                                  "got %2")
                                  .arg(lineNo, field(8));
            else
                t.repeats = static_cast<int>(*repeats);
        }
        out.tasks.push_back(std::move(t));
    }
    if (out.tasks.empty() && out.errors.isEmpty())
        out.errors << Text::tr("the clipboard holds no task rows");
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
