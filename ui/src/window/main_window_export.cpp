// File > Export all tabs (issue #13): every tab with a result as PNG + CSV into one folder,
// through the single-view export code (writeExportPng / writeExportCsv).
#include <QDir>
#include <QFileDialog>
#include <QSettings>
#include <QTabWidget>

#include "strutt/ui/plots/export_dialog.h"
#include "strutt/ui/plots/exportable_view.h"
#include "strutt/ui/window/main_window.h"

namespace strutt::ui {

QStringList MainWindow::exportAllTabs(const QString& folder, QString* error) {
    QStringList written;
    if (!QDir().mkpath(folder)) {
        if (error != nullptr) *error = tr("Cannot create the folder %1").arg(folder);
        return written;
    }
    const QDir dir(folder);
    auto s = settings();
    const QSize size = ExportDialog::rememberedSize(s.get());
    const double dpi = ExportDialog::rememberedDpi(s.get());
    QStringList skipped;
    for (const auto& v : m_views) {
        if (!v.exportable->hasExportableResult()) {
            skipped.push_back(v.exportable->exportName());
            continue;
        }
        const QString base = dir.filePath(v.exportable->exportName());
        QString why;
        if (!writeExportPng(base + QStringLiteral(".png"), *v.exportable, size, dpi, &why) ||
            !writeExportCsv(base + QStringLiteral(".csv"), *v.exportable, &why)) {
            if (error != nullptr) *error = why;
            return written;
        }
        written << base + QStringLiteral(".png") << base + QStringLiteral(".csv");
    }
    setMessage(skipped.isEmpty()
                   ? tr("Exported %1 files to %2").arg(written.size()).arg(folder)
                   : tr("Exported %1 files to %2 (no result yet: %3)").arg(written.size()).arg(folder, skipped.join(QStringLiteral(", "))));
    return written;
}

void MainWindow::exportAllTabsDialog() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Export all tabs to folder"));
    if (folder.isEmpty()) return;
    QString error;
    const QStringList written = exportAllTabs(folder, &error);
    if (!error.isEmpty()) showError(tr("Export all tabs"), error);
}

}  // namespace strutt::ui
