#pragma once
// File > Export: one dialog for every result view (PNG / SVG / CSV, size, DPI).

#include <QDialog>
#include <QList>
#include <QSize>
#include <QString>

class QComboBox;
class QLabel;
class QLineEdit;
class QSettings;
class QSpinBox;

namespace strutt::ui {

class ExportableView;

enum class ExportFormat { Png, Svg, Csv };

/// Writes one view in one format (atomically; the previous file stays on failure). dpi is used
/// for PNG only. Returns false with *error naming the file and the problem.
bool exportView(const ExportableView& view, ExportFormat format, const QString& file, QSize size,
                double dpi, QString* error = nullptr);

/// The dialog; also a non-interactive API (setters + exportNow()) for tests and scripts.
/// Size and DPI are read from and, after a successful export, written to the QSettings
/// (keys export/width, export/height, export/dpi). GUI thread only.
class ExportDialog : public QDialog {
    Q_OBJECT

public:
    struct Target {
        QString title;
        ExportableView* view = nullptr;
    };
    static constexpr QSize kDefaultSize{1200, 800};
    static constexpr double kDefaultDpi = 96.0;

    /// settings: not owned, may be null (then nothing is remembered).
    ExportDialog(QList<Target> targets, int current, QSettings* settings, QWidget* parent = nullptr);

    void setViewIndex(int index);
    [[nodiscard]] int viewIndex() const;
    void setFormat(ExportFormat format);
    [[nodiscard]] ExportFormat format() const;
    void setFileName(const QString& file);
    [[nodiscard]] QString fileName() const;
    void setImageSize(QSize size);
    [[nodiscard]] QSize imageSize() const;
    void setDpi(double dpi);
    [[nodiscard]] double dpi() const;

    /// Exports with the current choices; on success remembers size and DPI.
    bool exportNow(QString* error = nullptr);
    /// The saved (or default) size and DPI.
    [[nodiscard]] static QSize rememberedSize(QSettings* settings);
    [[nodiscard]] static double rememberedDpi(QSettings* settings);

    void accept() override;

private:
    void updateFileSuffix();
    void browse();

    QList<Target> m_targets;
    QSettings* m_settings;
    QComboBox* m_view = nullptr;
    QComboBox* m_format = nullptr;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
    QSpinBox* m_dpi = nullptr;
    QLineEdit* m_file = nullptr;
    QLabel* m_error = nullptr;
};

}  // namespace strutt::ui
