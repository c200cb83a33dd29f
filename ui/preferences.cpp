#include "preferences.h"

#include <QFileInfo>

namespace lpg::ui {

namespace preferences {
const Preference<QByteArray> mainWindowGeometry("MainWindow/geometry");
const Preference<QByteArray> mainWindowState("MainWindow/state");
const Preference<QStringList> recentFiles("Files/recent");
const Preference<QString> lastDirectory("Files/lastDirectory");
const Preference<bool> germanCsv("Export/germanCsv", false);
} // namespace preferences

void addRecentFile(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = preferences::recentFiles.get();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxRecentFiles)
        list.removeLast();
    preferences::recentFiles.set(list);
    preferences::lastDirectory.set(QFileInfo(absolute).absolutePath());
}

} // namespace lpg::ui
