#pragma once

// File → Export Report…: the study as a PDF (QPdfWriter) — what an engineer attaches to it. A
// title page (plan, machine, date, LPG version, the paper's citation, contents), the plan's
// task table, the machine's parameters (key, value, unit), the charts (ChartPanel::render), the
// summary (plan and actuator figures in the units of profile/summaryfields.h), the powertrain
// variant table (per hour, per shift, per cycle, savings against the first) and the energy-flow
// diagram of every variant (SankeyView::render); page numbers "n / N" in the footer. Written
// atomically (QSaveFile): a failed export leaves the previous file. Nothing here computes:
// every figure is the computation's, formatted with its unit.

#include "powertrain/powertrain.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <vector>

class QWidget;

namespace lpg::ui {

class ChartPanel;
class PlanDocument;

class ReportPdf {
    Q_DECLARE_TR_FUNCTIONS(lpg::ui::ReportPdf)

public:
    //! A table of the report: a header and rows; a section row spans the table in bold.
    struct Table {
        QStringList header;
        struct Row {
            QStringList cells;
            bool section = false;
        };
        std::vector<Row> rows;
    };

    //! The variant table: a row per figure (name, unit, then one column per variant), grouped
    //! per hour, per shift, per cycle and savings against the first; figures that apply to no
    //! variant are left out, "–" where one does not apply. (A shared variant table model may
    //! replace this later.)
    static Table variantTable(const std::vector<pt::VariantResult>& variants);

    //! Writes the report of the document's current computation (waits for it) to `path`. The
    //! charts are drawn as `charts` shows them (zoom, load quantity, hidden series; null: as
    //! a new panel would). Returns false with a one-line reason; `pages` (optional) receives
    //! the page count.
    static bool write(PlanDocument& document, ChartPanel* charts, const QString& path,
                      QString& error, int* pages = nullptr);

    //! Asks for the file (`suggestion` first), writes behind a wait cursor and shows problems
    //! in a dialog. Returns the note for the status bar (empty if cancelled).
    static QString exportInteractively(PlanDocument& document, ChartPanel* charts, QWidget* parent,
                                       const QString& suggestion);
};

} // namespace lpg::ui
