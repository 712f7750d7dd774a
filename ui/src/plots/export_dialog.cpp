#include "strutt/ui/plots/export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

#include "strutt/ui/plots/exportable_view.h"

namespace strutt::ui {
namespace {

QString suffixOf(ExportFormat format) {
    switch (format) {
    case ExportFormat::Png: return QStringLiteral("png");
    case ExportFormat::Svg: return QStringLiteral("svg");
    case ExportFormat::Csv: return QStringLiteral("csv");
    }
    return {};
}

}  // namespace

bool exportView(const ExportableView& view, ExportFormat format, const QString& file, QSize size,
                double dpi, QString* error) {
    if (!view.hasExportableResult()) {
        if (error != nullptr)
            *error = QStringLiteral("cannot write %1: the %2 view has no result yet")
                         .arg(file, view.exportName());
        return false;
    }
    switch (format) {
    case ExportFormat::Png: return writeExportPng(file, view, size, dpi, error);
    case ExportFormat::Svg: return writeExportSvg(file, view, size, error);
    case ExportFormat::Csv: return writeExportCsv(file, view, error);
    }
    return false;
}

ExportDialog::ExportDialog(QList<Target> targets, int current, QSettings* settings, QWidget* parent)
    : QDialog(parent), m_targets(std::move(targets)), m_settings(settings) {
    setWindowTitle(tr("Export"));
    setMinimumWidth(480);
    setObjectName(QStringLiteral("exportDialog"));
    m_view = new QComboBox(this);
    for (const auto& t : m_targets) m_view->addItem(t.title);
    m_format = new QComboBox(this);
    m_format->addItem(tr("PNG image"), static_cast<int>(ExportFormat::Png));
    m_format->addItem(tr("SVG vector image"), static_cast<int>(ExportFormat::Svg));
    m_format->addItem(tr("CSV numbers"), static_cast<int>(ExportFormat::Csv));
    m_width = new QSpinBox(this);
    m_height = new QSpinBox(this);
    for (QSpinBox* box : {m_width, m_height}) {
        box->setRange(16, 20000);
        box->setSuffix(tr(" px"));
    }
    m_dpi = new QSpinBox(this);
    m_dpi->setRange(24, 1200);
    m_dpi->setSuffix(tr(" dpi"));
    const QSize size = rememberedSize(settings);
    m_width->setValue(size.width());
    m_height->setValue(size.height());
    m_dpi->setValue(static_cast<int>(std::lround(rememberedDpi(settings))));
    m_file = new QLineEdit(this);
    auto* browseButton = new QPushButton(tr("Browse\u2026"), this);
    connect(browseButton, &QPushButton::clicked, this, &ExportDialog::browse);
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browseButton);
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(m_width);
    sizeRow->addWidget(new QLabel(QStringLiteral("\u00d7"), this));
    sizeRow->addWidget(m_height);
    sizeRow->addStretch(1);
    m_error = new QLabel(this);
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->setWordWrap(true);
    m_error->hide();

    auto* form = new QFormLayout;
    form->addRow(tr("View"), m_view);
    form->addRow(tr("Format"), m_format);
    form->addRow(tr("Size"), sizeRow);
    form->addRow(tr("Resolution"), m_dpi);
    form->addRow(tr("File"), fileRow);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Save)->setText(tr("Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_error);
    layout->addWidget(buttons);

    const auto formatChanged = [this] {
        const bool image = format() != ExportFormat::Csv;
        m_width->setEnabled(image);
        m_height->setEnabled(image);
        m_dpi->setEnabled(format() == ExportFormat::Png);
        updateFileSuffix();
    };
    connect(m_format, &QComboBox::currentIndexChanged, this, formatChanged);
    connect(m_view, &QComboBox::currentIndexChanged, this, [this] { updateFileSuffix(); });
    setViewIndex(current);
    formatChanged();
}

void ExportDialog::setViewIndex(int index) {
    if (index >= 0 && index < m_view->count()) m_view->setCurrentIndex(index);
}
int ExportDialog::viewIndex() const { return m_view->currentIndex(); }
void ExportDialog::setFormat(ExportFormat f) { m_format->setCurrentIndex(m_format->findData(static_cast<int>(f))); }
ExportFormat ExportDialog::format() const { return static_cast<ExportFormat>(m_format->currentData().toInt()); }
void ExportDialog::setFileName(const QString& file) { m_file->setText(file); }
QString ExportDialog::fileName() const { return m_file->text(); }
void ExportDialog::setImageSize(QSize size) {
    m_width->setValue(size.width());
    m_height->setValue(size.height());
}
QSize ExportDialog::imageSize() const { return {m_width->value(), m_height->value()}; }
void ExportDialog::setDpi(double value) { m_dpi->setValue(static_cast<int>(std::lround(value))); }
double ExportDialog::dpi() const { return m_dpi->value(); }

QSize ExportDialog::rememberedSize(QSettings* settings) {
    if (settings == nullptr) return kDefaultSize;
    const int w = settings->value(QStringLiteral("export/width"), kDefaultSize.width()).toInt();
    const int h = settings->value(QStringLiteral("export/height"), kDefaultSize.height()).toInt();
    return w > 0 && h > 0 ? QSize(w, h) : kDefaultSize;
}

double ExportDialog::rememberedDpi(QSettings* settings) {
    if (settings == nullptr) return kDefaultDpi;
    const double d = settings->value(QStringLiteral("export/dpi"), kDefaultDpi).toDouble();
    return d > 0 ? d : kDefaultDpi;
}

bool ExportDialog::exportNow(QString* error) {
    QString message;
    const int index = viewIndex();
    bool ok = false;
    if (index < 0 || index >= m_targets.size() || m_targets[index].view == nullptr) {
        message = tr("no view to export");
    } else if (fileName().isEmpty()) {
        message = tr("choose a file to export to");
    } else {
        ok = exportView(*m_targets[index].view, format(), fileName(), imageSize(), dpi(), &message);
    }
    if (!ok) {
        m_error->setText(message);
        m_error->show();
        if (error != nullptr) *error = message;
        return false;
    }
    m_error->hide();
    if (m_settings != nullptr && format() != ExportFormat::Csv) {
        m_settings->setValue(QStringLiteral("export/width"), imageSize().width());
        m_settings->setValue(QStringLiteral("export/height"), imageSize().height());
        if (format() == ExportFormat::Png) m_settings->setValue(QStringLiteral("export/dpi"), dpi());
    }
    return true;
}

void ExportDialog::accept() {
    if (exportNow()) QDialog::accept();
}

void ExportDialog::updateFileSuffix() {
    const QString suffix = suffixOf(format());
    QString file = fileName();
    const int index = viewIndex();
    if (file.isEmpty() && index >= 0 && index < m_targets.size() && m_targets[index].view != nullptr)
        file = QDir::home().filePath(m_targets[index].view->exportName());
    if (file.isEmpty()) return;
    const QFileInfo info(file);
    // "pair-response" becomes "pair-stability" when the view changes (issue #13).
    QString base = info.completeBaseName();
    if (index >= 0 && index < m_targets.size() && m_targets[index].view != nullptr) {
        const QString name = m_targets[index].view->exportName();
        for (const auto& t : m_targets) {
            if (t.view == nullptr) continue;
            const QString other = QLatin1Char('-') + t.view->exportName();
            if (base.endsWith(other)) {
                base = base.left(base.size() - other.size()) + QLatin1Char('-') + name;
                break;
            }
            if (base == t.view->exportName()) {
                base = name;
                break;
            }
        }
    }
    setFileName(info.path() + QLatin1Char('/') + base + QLatin1Char('.') + suffix);
}

void ExportDialog::browse() {
    const QString suffix = suffixOf(format());
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Export to"), fileName(), tr("%1 files (*.%2)").arg(suffix.toUpper(), suffix));
    if (!file.isEmpty()) setFileName(file);
}

}  // namespace strutt::ui
