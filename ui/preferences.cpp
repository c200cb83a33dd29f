#include "preferences.h"

#include <QFileInfo>

namespace lpg::ui {

namespace preferences {
const Preference<QByteArray> mainWindowGeometry("MainWindow/geometry");
const Preference<QByteArray> mainWindowState("MainWindow/state");
const Preference<QByteArray> centralSplitterState("MainWindow/centralSplitter");
const Preference<QStringList> recentFiles("Files/recent");
const Preference<QString> lastDirectory("Files/lastDirectory");
const Preference<bool> germanCsv("Export/germanCsv", false);
const Preference<QSize> chartExportSize("Export/chartSize", QSize(1600, 1000));
const Preference<int> playbackSpeed("Pose/playbackSpeed", 1);
const Preference<QString> language("General/language");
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
