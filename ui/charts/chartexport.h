#pragma once

// Chart export: the stacked charts as a PNG or SVG file (by suffix) of a chosen size, the
// file and size dialogs in front of it, and the CSV of a time window of the profile. The
// charts are drawn by ChartPanel::render(); this writes them.

#include <QCoreApplication>
#include <QSize>
#include <QString>

#include <cstddef>
#include <vector>

namespace lpg {
class Profile;
}

namespace lpg::ui {

class ChartPanel;

class ChartExport {
    Q_DECLARE_TR_FUNCTIONS(lpg::ui::ChartPanel)

public:
    //! Writes the panel's charts to `path`, `size` pixels (at least 200 × 150); an SVG's title
    //! and description name `documentName` and the time window. False with `error` set if
    //! there are no charts or the file could not be written.
    static bool writeImage(ChartPanel& panel, const QString& documentName, const QString& path,
                           QSize size, QString& error);
    //! Asks for a file and a size (remembered in the preferences), then writes the image.
    //! Returns the note for the status bar; empty if the user cancelled.
    static QString exportInteractively(ChartPanel& panel, const QString& documentName);

    //! Samples `t0` … `t1` (those in the window) as CSV: time, the active tasks and
    //! `channels` (time first, in display units), in the core's CSV format (io::csvHeader
    //! names, io::appendCsvNumber), German with `germanFormat`.
    static QString rangeCsv(const Profile& profile, const std::vector<std::size_t>& channels,
                            double t0, double t1, bool germanFormat);
};

} // namespace lpg::ui
