#pragma once

// The plan check of the latest computation as a list: severity, task, time, text.

#include "profile/compute.h"

#include <QAbstractTableModel>

#include <memory>
#include <vector>

namespace lpg::ui {

class PlanDocument;

class CheckMessageModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum class Column { Severity, Task, Time, Text, Count };
    static constexpr int column(Column c) { return static_cast<int>(c); }
    enum Role {
        TaskRole = Qt::UserRole + 1, //!< 0-based task index, −1 for the plan
        SeverityRole,                //!< lpg::Severity as int
        TimeRole                     //!< the time the message is about [s], invalid if none
    };

    explicit CheckMessageModel(PlanDocument* document, QObject* parent = nullptr);

    //! Whether Info messages (derived ramps …) are listed.
    void setShowInfo(bool show);
    bool showInfo() const { return showInfo_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    //! "2 adjustments, 1 warning, 0 errors".
    QString summaryText() const;

private:
    void refresh();

    PlanDocument* document_;
    bool showInfo_ = false;
    //! The computation shown (immutable and shared) and the rows of it that are listed.
    std::shared_ptr<const Computation> computation_;
    std::vector<const Message*> rows_;
};

//! Translated severity name ("error", "warning", "adjusted", "info"): the core's severityName(),
//! the same word as in the CLI's output and the summary files.
QString severityDisplayName(Severity s);
//! Icon for a severity: a red cross, an amber triangle, a blue arrow, a grey i.
QIcon severityDisplayIcon(Severity s);

} // namespace lpg::ui
