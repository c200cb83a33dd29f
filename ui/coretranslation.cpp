#include "coretranslation.h"

#include "core/text.h"

#include <QCoreApplication>

namespace lpg::ui {

namespace {
std::string translateWithQt(const char* context, const char* source) {
    return QCoreApplication::translate(context, source).toStdString();
}
} // namespace

void installCoreTranslation() {
    setTranslateHook(&translateWithQt);
}

} // namespace lpg::ui
