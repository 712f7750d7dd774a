#pragma once
// Modes view (issue #5): natural frequencies, mass-normalised mode shapes and the mesh strain
// energy fraction k-bar delta_n^2 / omega_n^2 of every mode of the mesh-averaged system
// (core modalAnalysis, Eqs. 14 and 32). A table and a picture (one bar panel per mode, one
// bar per DOF, plus the energy fractions). Synchronous (cheap). Each panel is a Qt Charts bar
// chart (issue #14) in a PlotView (zoom, pan, read-out of the bar under the cursor, context menu).

#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "strutt/model/model.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/plots/exportable_view.h"

class QGridLayout;
class QTableWidget;

namespace strutt::ui {

class PlotView;
namespace detail {
class PlotChart;
}

class ModesView : public QWidget, public ExportableView {
    Q_OBJECT

public:
    /// Mode panels at most (the five degrees of freedom of the gear pair) plus the energy panel.
    static constexpr int kMaxPanels = 6;

    explicit ModesView(QWidget* parent = nullptr);
    ~ModesView() override;

    /// Recomputes for scene. A Hill scene or an invalid scene shows a message instead.
    void setScene(const strutt::Scene& scene);

    [[nodiscard]] const std::optional<strutt::ModalData>& modalData() const { return m_modes; }
    [[nodiscard]] QString message() const { return m_message; }
    /// The frequency table (mode, type, frequency, omega, mesh energy, shape components).
    [[nodiscard]] QTableWidget* table() const { return m_table; }
    /// Panels shown: one per mode, then the mesh strain energy fractions (1 with the message).
    [[nodiscard]] int panelCount() const;
    /// Panel i on screen (0 <= i < kMaxPanels; the ones past panelCount() are hidden).
    [[nodiscard]] PlotView* plotView(int i) const { return m_plots[static_cast<std::size_t>(i)]; }
    /// A fresh chart of panel i from the result: mode i (i < modes) or the energy fractions.
    [[nodiscard]] std::unique_ptr<detail::PlotChart> buildChart(int i) const;

    // ExportableView
    [[nodiscard]] QString exportName() const override { return QStringLiteral("modes"); }
    [[nodiscard]] bool hasExportableResult() const override { return m_modes.has_value(); }
    void paintExport(QPainter& painter, const QRectF& target) const override;
    /// "mode,kind,frequency,omega,mesh_energy_fraction,u,x1,y1,x2,y2": one row per mode in
    /// core order (rotational ascending, then translational); frequency = omega / 2 pi (Hz for
    /// SI scenes), shape = the mass-normalised column of ModalData::shapes.
    [[nodiscard]] QString csvText() const override;

signals:
    void resultChanged();

private:
    void fillTable();
    void arrange();
    QString readout(int panel, QPointF value) const;
    /// Columns of the panel grid: 2 for up to 4 panels, else 3.
    [[nodiscard]] int columns() const;

    strutt::Scene m_scene;
    std::optional<strutt::ModalData> m_modes;
    QString m_message = QStringLiteral("No scene");
    QTableWidget* m_table = nullptr;
    QGridLayout* m_grid = nullptr;
    std::vector<PlotView*> m_plots;
};

}  // namespace strutt::ui
