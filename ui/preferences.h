#pragma once

// Typed settings, declared once (Tiled's preferences.h: Preference<T>). Nothing else in LPG
// spells a QSettings key.

#include <QByteArray>
#include <QSettings>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVariant>

namespace lpg::ui {

//! One QSettings entry with its type and default.
template <class T>
class Preference {
public:
    Preference(const char* key, T defaultValue = T())
        : key_(QString::fromLatin1(key))
        , default_(std::move(defaultValue)) {}

    T get() const {
        const QVariant v = QSettings().value(key_);
        return v.isValid() && v.canConvert<T>() ? v.value<T>() : default_;
    }
    void set(const T& value) const { QSettings().setValue(key_, QVariant::fromValue(value)); }
    void clear() const { QSettings().remove(key_); }
    const QString& key() const { return key_; }

private:
    QString key_;
    T default_;
};

//! Every setting LPG keeps.
namespace preferences {
extern const Preference<QByteArray> mainWindowGeometry;   //!< QMainWindow::saveGeometry()
extern const Preference<QByteArray> mainWindowState;      //!< QMainWindow::saveState() (docks)
extern const Preference<QByteArray> centralSplitterState; //!< plan / charts splitter
extern const Preference<QStringList> recentFiles;         //!< most recent first
extern const Preference<QString> lastDirectory;           //!< of the last file dialog
extern const Preference<bool> germanCsv;                  //!< CSV export with ';' and decimal comma
extern const Preference<QSize> chartExportSize;           //!< pixels of the last chart image export
extern const Preference<int> playbackSpeed;               //!< pose-view playback: 1×, 2× or 5×
extern const Preference<QString> language; //!< "" = the system's, else "en", "de" (next start)
} // namespace preferences

//! The most entries of File → Open Recent.
inline constexpr int kMaxRecentFiles = 8;

//! Puts `path` first in the recent-files list (no duplicates, at most kMaxRecentFiles).
void addRecentFile(const QString& path);

} // namespace lpg::ui
