#include "units.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace lpg::ui {

QString toQString(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QString formatNumber(double value, int significant) {
    if (!std::isfinite(value))
        return value > 0   ? QStringLiteral("∞")
               : value < 0 ? QStringLiteral("−∞")
                           : QStringLiteral("–");
    if (value == 0)
        value = 0; // no "-0"
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(value, 'g', significant);
}

QString unitText(std::string_view unit) {
    QString u = toQString(unit);
    if (u == QLatin1StringView("deg"))
        return QStringLiteral("°");
    if (u.startsWith(QLatin1StringView("deg/")))
        return QStringLiteral("°") + u.mid(3);
    return u;
}

QString unitSuffix(const QString& unit) {
    if (unit.isEmpty() || unit.startsWith(QChar(u'°')) || unit == QLatin1StringView("%"))
        return unit;
    return QLatin1Char(' ') + unit;
}

QString formatQuantity(double value, const QString& unit, int significant) {
    return formatNumber(value, significant) + unitSuffix(unit);
}

QString dofUnitText(DofKind kind, int derivative) {
    return unitText(dofUnit(kind, derivative));
}

QString machineText(const char* context, std::string_view text, const Machine* machine) {
    const std::string source(text);
    const std::string id = machine ? std::string(machine->type().id) : std::string();
    // Qt falls back to the entry without disambiguation when there is no machine-specific one.
    return QCoreApplication::translate(context, source.c_str(), id.empty() ? nullptr : id.c_str());
}

QString taskKindLabel(const TaskKind& kind) {
    return QCoreApplication::translate("TaskKind", std::string(kind.label).c_str());
}

QString taskKindHelp(const TaskKind& kind) {
    return QCoreApplication::translate("TaskKindHelp", std::string(kind.help).c_str());
}

} // namespace lpg::ui
