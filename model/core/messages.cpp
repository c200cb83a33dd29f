#include "messages.h"

#include "text.h"

#include <algorithm>

namespace lpg {

void Messages::append(const Messages& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Messages::hasErrors() const {
    return count(Severity::Error) > 0;
}

std::size_t Messages::count(Severity s) const {
    return static_cast<std::size_t>(std::count_if(
        items_.begin(), items_.end(), [s](const Message& m) { return m.severity == s; }));
}

std::string severityName(Severity s) {
    switch (s) {
    case Severity::Info:
        return translate("Messages", "info");
    case Severity::Adjustment:
        return translate("Messages", "adjusted");
    case Severity::Warning:
        return translate("Messages", "warning");
    case Severity::Error:
        return translate("Messages", "error");
    }
    return {};
}

std::string taskLabel(int index, const std::string& taskName) {
    return substitute(translate("Messages", "task %1 (%2)"), {std::to_string(index + 1), taskName});
}

} // namespace lpg
