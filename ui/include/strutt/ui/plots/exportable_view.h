#pragma once
// The contract every result view of the main window implements, so that one export dialog,
// the clipboard action and the --screenshot mode serve all of them: the same painting goes to
// the screen, to PNG (any size and DPI) and to SVG, and the CSV holds the numbers of the core
// result the view shows (not re-sampled pixels).

#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>

namespace strutt::ui {

class ExportableView {
public:
    virtual ~ExportableView() = default;

    /// Short name used in menus and as the default export file stem ("stability", "mesh", ...).
    [[nodiscard]] virtual QString exportName() const = 0;
    /// True when there is a result to export (false while nothing has been computed yet).
    [[nodiscard]] virtual bool hasExportableResult() const = 0;
    /// Paints the view's picture (plot, axes, legend) into target in logical units; used for
    /// the screen, PNG and SVG alike.
    virtual void paintExport(QPainter& painter, const QRectF& target) const = 0;
    /// The CSV text (header line + rows, '.' decimal separator, locale independent) of the
    /// numbers the view shows, exactly as the core result holds them.
    [[nodiscard]] virtual QString csvText() const = 0;
};

/// size pixels at dpi (stored as the image resolution), white background, painted by
/// view.paintExport. Null image for an empty size.
[[nodiscard]] QImage renderExportImage(const ExportableView& view, QSize size, double dpi = 96);
/// Atomic (QSaveFile) writers; false with *error naming the file on failure, the previous file
/// left byte-identical.
bool writeExportPng(const QString& file, const ExportableView& view, QSize size, double dpi,
                    QString* error = nullptr);
bool writeExportSvg(const QString& file, const ExportableView& view, QSize size,
                    QString* error = nullptr);
bool writeExportCsv(const QString& file, const ExportableView& view, QString* error = nullptr);

}  // namespace strutt::ui
