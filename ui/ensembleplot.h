#pragma once

// A small QPainter plot for the ensemble's results (variability.md §3): lines, P5–P95 bands and
// a histogram on linear axes with titles and units, a legend, an empty-state text. The time
// charts of the plan are the chart panel's (Qt Charts behind its backend seam); these plots
// are static summaries and need no zoom or cursor.

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>

namespace lpg::ui {

class EnsemblePlot : public QWidget {
    Q_OBJECT

public:
    struct Line {
        QString name;
        QList<QPointF> points;
        QColor colour;
        Qt::PenStyle style = Qt::SolidLine;
    };
    //! A filled band between two curves on the same x values.
    struct Band {
        QString name;
        QList<double> x, lower, upper;
        QColor colour;
    };
    //! Histogram bars: bin i covers [x0 + i·width, x0 + (i+1)·width).
    struct Bars {
        QString name;
        double x0 = 0, width = 1;
        QList<int> counts;
        QColor colour;
    };

    explicit EnsemblePlot(QWidget* parent = nullptr);

    void setAxisTitles(const QString& x, const QString& y);
    //! Shown instead of the plot while there is nothing to draw.
    void setEmptyText(const QString& text);
    void clear();
    void addLine(Line line);
    void addBand(Band band);
    void setBars(Bars bars);
    bool isEmpty() const;

    // Introspection (tests).
    int lineCount() const { return static_cast<int>(lines_.size()); }
    int bandCount() const { return static_cast<int>(bands_.size()); }
    const Line& line(int i) const { return lines_.at(i); }
    const Band& band(int i) const { return bands_.at(i); }
    const Bars& bars() const { return bars_; }
    QString xTitle() const { return xTitle_; }
    QString yTitle() const { return yTitle_; }

    QSize sizeHint() const override { return {420, 260}; }
    QSize minimumSizeHint() const override { return {160, 90}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QList<Line> lines_;
    QList<Band> bands_;
    Bars bars_;
    QString xTitle_, yTitle_, empty_;
};

} // namespace lpg::ui
