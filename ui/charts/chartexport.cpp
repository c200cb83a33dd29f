#include "chartexport.h"

#include "chartpanel.h"

#include "preferences.h"
#include "units.h"

#include "io/csvwriter.h"
#include "profile/profilequery.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QImage>
#include <QPainter>
#include <QSpinBox>
#include <QSvgGenerator>

namespace lpg::ui {

bool ChartExport::writeImage(ChartPanel& panel, const QString& documentName, const QString& path,
                             QSize size, QString& error) {
    if (panel.chartCount() == 0) {
        error = tr("There are no charts to export: the plan has no computed profile.");
        return false;
    }
    size = size.expandedTo(QSize(200, 150));
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QStringLiteral("svg")) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setResolution(96); // CSS pixels: a viewer shows it at `size`
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(tr("LPG charts — %1").arg(documentName));
        svg.setDescription(tr("Load profile of %1, %2 to %3")
                               .arg(documentName,
                                    formatQuantity(panel.viewStart(), QStringLiteral("s")),
                                    formatQuantity(panel.viewEnd(), QStringLiteral("s"))));
        QPainter painter;
        if (!painter.begin(&svg)) {
            error = tr("Could not write %1.").arg(path);
            return false;
        }
        panel.render(&painter, QRectF(QPointF(0, 0), QSizeF(size)));
        painter.end();
    } else {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(panel.palette().color(QPalette::Base));
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::TextAntialiasing);
        panel.render(&painter, QRectF(QPointF(0, 0), QSizeF(size)));
        painter.end();
        if (!image.save(path, "PNG")) {
            error = tr("Could not write %1.").arg(path);
            return false;
        }
    }
    if (QFileInfo(path).size() <= 0) {
        error = tr("Could not write %1.").arg(path);
        return false;
    }
    return true;
}

QString ChartExport::exportInteractively(ChartPanel& panel, const QString& documentName) {
    if (panel.chartCount() == 0)
        return tr("There are no charts to export.");
    const QString png = tr("PNG image (*.png)");
    const QString svg = tr("SVG drawing (*.svg)");
    QString selected = png;
    const QString dir = preferences::lastDirectory.get();
    QString path = QFileDialog::getSaveFileName(&panel, tr("Export Charts"),
                                                dir.isEmpty() ? QStringLiteral("charts.png")
                                                              : dir + QStringLiteral("/charts.png"),
                                                png + QStringLiteral(";;") + svg, &selected);
    if (path.isEmpty())
        return {};
    const QString wanted = selected == svg ? QStringLiteral("svg") : QStringLiteral("png");
    if (QFileInfo(path).suffix().toLower() != wanted)
        path += QLatin1Char('.') + wanted;

    QDialog dialog(&panel);
    dialog.setWindowTitle(tr("Image Size"));
    auto* form = new QFormLayout(&dialog);
    auto* width = new QSpinBox(&dialog);
    auto* height = new QSpinBox(&dialog);
    const QSize last = preferences::chartExportSize.get();
    for (QSpinBox* box : {width, height}) {
        box->setRange(200, 10000);
        box->setSuffix(tr(" px"));
    }
    width->setValue(last.width());
    height->setValue(last.height());
    form->addRow(tr("&Width:"), width);
    form->addRow(tr("&Height:"), height);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return {};
    const QSize size(width->value(), height->value());
    preferences::chartExportSize.set(size);
    preferences::lastDirectory.set(QFileInfo(path).absolutePath());
    QString error;
    if (!writeImage(panel, documentName, path, size, error))
        return error;
    return tr("Exported the charts to %1").arg(path);
}

QString ChartExport::rangeCsv(const Profile& p, const std::vector<std::size_t>& channels, double t0,
                              double t1, bool germanFormat) {
    const io::CsvFormat format = germanFormat ? io::CsvFormat::german() : io::CsvFormat();
    ChannelLayout sub;
    sub.time = 0;
    for (std::size_t c : channels)
        sub.specs.push_back(p.layout.specs[c]);
    std::string out = io::csvHeader(sub, format.separator);
    out += "\r\n";
    const std::size_t k0 = sampleAtOrAfter(p, t0);
    const std::size_t k1 = sampleAtOrBefore(p, t1);
    for (std::size_t k = k0; k <= k1; ++k) {
        for (std::size_t j = 0; j < channels.size(); ++j) {
            if (j > 0)
                out += format.separator;
            io::appendCsvNumber(out, displayValue(p, channels[j], k), format.decimal);
            if (j == 0) {
                out += format.separator;
                out += activeTaskSet(p, k);
            }
        }
        out += "\r\n";
    }
    return QString::fromStdString(out);
}

} // namespace lpg::ui
