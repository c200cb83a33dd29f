#include "files.h"

#include "core/text.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#if defined(__linux__)
#include <fcntl.h>
#endif

namespace lpg::io {

namespace {
QString q(const std::string& s) {
    return QString::fromStdString(s);
}
std::string s(const QString& q) {
    return q.toStdString();
}
} // namespace

std::optional<std::string> readFile(const std::string& path, std::string& error,
                                    std::size_t maxBytes) {
    QFileInfo info(q(path));
    if (!info.exists()) {
        error = substitute(translate("Files", "%1: no such file"), {path});
        return std::nullopt;
    }
    if (info.isDir()) {
        error = substitute(translate("Files", "%1: is a directory, not a file"), {path});
        return std::nullopt;
    }
    QFile f(q(path));
    if (!f.open(QIODevice::ReadOnly)) {
        error = substitute(translate("Files", "%1: cannot open (%2)"), {path, s(f.errorString())});
        return std::nullopt;
    }
    if (static_cast<std::size_t>(f.size()) > maxBytes) {
        error = substitute(translate("Files", "%1: the file is too large (%2 MB; at most %3 MB)"),
                           {path, std::to_string(f.size() >> 20), std::to_string(maxBytes >> 20)});
        return std::nullopt;
    }
    // Read straight into the string (no second copy of a large file).
    std::string data(static_cast<std::size_t>(f.size()), '\0');
    qint64 got = 0;
    while (got < f.size()) {
        const qint64 n = f.read(data.data() + got, f.size() - got);
        if (n <= 0)
            break;
        got += n;
    }
    if (f.error() != QFileDevice::NoError || got != f.size()) {
        error = substitute(translate("Files", "%1: read error (%2)"), {path, s(f.errorString())});
        return std::nullopt;
    }
    return data;
}

bool checkWritable(const std::string& path, std::string& error) {
    const QFileInfo info(q(path));
    const QDir dir = info.absoluteDir();
    if (!dir.exists()) {
        error = substitute(translate("Files", "cannot write %1: the directory %2 does not exist"),
                           {path, s(QDir::toNativeSeparators(dir.absolutePath()))});
        return false;
    }
    if (info.exists() && info.isDir()) {
        error = substitute(translate("Files", "cannot write %1: it is a directory"), {path});
        return false;
    }
    return true;
}

bool writeFileAtomically(const std::string& path,
                         const std::function<bool(const ChunkWriter&)>& produce,
                         std::string& error) {
    if (!checkWritable(path, error))
        return false;
    QSaveFile f(q(path));
    if (!f.open(QIODevice::WriteOnly)) {
        error = substitute(translate("Files", "cannot write %1: %2"), {path, s(f.errorString())});
        return false;
    }
    bool writeFailed = false;
    qint64 written = 0;     // bytes handed to the file
    qint64 writtenBack = 0; // bytes whose writeback to the disk has been started
    const ChunkWriter writer = [&](const char* data, std::size_t size) {
        if (writeFailed)
            return false;
        if (f.write(data, static_cast<qint64>(size)) != static_cast<qint64>(size)) {
            writeFailed = true;
            return false;
        }
        written += static_cast<qint64>(size);
#if defined(__linux__) && defined(SYNC_FILE_RANGE_WRITE)
        // Start writing large files back to the disk while the rest is produced, so commit()'s
        // fsync waits for the last megabytes only (a hint: errors show up at the fsync).
        constexpr qint64 kWriteBackStep = qint64{8} << 20;
        if (written - writtenBack >= kWriteBackStep && f.flush()) {
            ::sync_file_range(f.handle(), writtenBack, written - writtenBack,
                              SYNC_FILE_RANGE_WRITE);
            writtenBack = written;
        }
#endif
        return true;
    };
    const bool produced = produce(writer);
    if (!produced || writeFailed) {
        if (writeFailed)
            error =
                substitute(translate("Files", "cannot write %1: %2"), {path, s(f.errorString())});
        else if (error.empty())
            error = substitute(translate("Files", "writing %1 was aborted"), {path});
        f.cancelWriting();
        return false;
    }
    if (!f.commit()) {
        error = substitute(translate("Files", "cannot write %1: %2"), {path, s(f.errorString())});
        return false;
    }
    return true;
}

bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error) {
    return writeFileAtomically(
        path, [&](const ChunkWriter& w) { return w(content.data(), content.size()); }, error);
}

} // namespace lpg::io
