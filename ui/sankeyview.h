#pragma once

// The "Energy Flows" view: the Sankey diagram of one powertrain variant of the latest
// computation (powertrain.md §3.3, pt::sankeyFlows per cycle), drawn with QPainter — the energy
// carrier on the left, work and every loss sink on the right, the recovered energy looping
// back over the top. Layout by SankeyLayout (pure); this names and colours the nodes, shows
// "from → to: x kWh per cycle (y % of the carrier)" on hover, offers a variant selector when
// the plan compares several, and exports PNG or SVG (as the chart export). Without a
// powertrain it says so.

#include "sankeylayout.h"

#include "powertrain/powertrain.h"

#include <QCoreApplication>
#include <QWidget>

#include <memory>
#include <string>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QPainter;

namespace lpg {
struct Computation;
class Machine;
} // namespace lpg

namespace lpg::ui {

class PlanDocument;

class SankeyView : public QWidget {
    Q_OBJECT

public:
    explicit SankeyView(PlanDocument* document, QWidget* parent = nullptr);
    ~SankeyView() override;

    // --- what is shown ----------------------------------------------------------------------
    //! Variants of the latest computation (0 without a powertrain).
    int variantCount() const;
    int currentVariant() const { return variant_; }
    void setCurrentVariant(int variant);
    QComboBox* variantBox() const { return variantBox_; }
    //! The flows of the shown variant, per cycle [J]; empty without a powertrain.
    const std::vector<pt::Flow>& flows() const { return flows_; }
    //! The text shown instead of a diagram; empty while there is one.
    QString emptyText() const;
    //! The diagram's layout as painted in the widget now (widget coordinates).
    SankeyLayout currentLayout() const;
    //! The hover text at a point of the widget: a band's "from → to: x kWh per cycle (y % of
    //! the carrier)", a node's "name: x kWh per cycle (y % of the carrier)", else "".
    QString toolTipAt(QPointF pos) const;

    // --- naming (also the PDF report's) -----------------------------------------------------
    //! Display name of a node ("Engine", "Boom", "Throttling loss").
    static QString nodeLabel(const std::string& id, const Computation* computation,
                             const Machine* machine);
    //! "Load sensing", "Electro-hydraulic", "Open centre".
    static QString supplyText(pt::Supply s);
    //! "Diesel", "Battery", "Fuel cell" …
    static QString driveText(pt::Drive d);
    //! "ls — load sensing, diesel".
    static QString variantTitle(const pt::VariantResult& v);

    // --- drawing and export -----------------------------------------------------------------
    //! Draws the diagram of `variant` (−1: the shown one) with its title into `target`, in the
    //! widget's palette and font; false (nothing drawn) without a powertrain.
    bool render(QPainter* painter, const QRectF& target, int variant = -1) const;
    //! Writes the diagram as PNG or SVG (by suffix), `size` pixels (at least 300 × 200).
    bool exportImage(const QString& path, QSize size, QString& error) const;
    QAction* exportAction() const { return export_; }

public slots:
    //! Asks for a file, then exports at the chart export size.
    void exportInteractively();

signals:
    void statusMessage(const QString& text);

protected:
    void paintEvent(QPaintEvent* event) override;
    bool event(QEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    void computationChanged();
    void selectVariant(int variant);
    //! The area below the selector row.
    QRectF diagramArea() const;
    struct Painted;
    //! Lays out and optionally paints the diagram of `variant` in `target`.
    Painted draw(QPainter* painter, const QRectF& target, int variant, int hoverBand) const;

    PlanDocument* document_;
    std::shared_ptr<const Computation> computation_;
    int variant_ = 0;
    std::vector<pt::Flow> flows_;
    int hoverBand_ = -1;
    QWidget* bar_;
    QLabel* variantLabel_;
    QComboBox* variantBox_;
    QAction* export_;
};

} // namespace lpg::ui
