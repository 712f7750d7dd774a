#pragma once
// Modes view (issue #5): natural frequencies, mass-normalised mode shapes and the mesh strain
// energy fraction k-bar delta_n^2 / omega_n^2 of every mode of the mesh-averaged system
// (core modalAnalysis, Eqs. 14 and 32). A table and a picture (one bar panel per mode, one
// bar per DOF, plus the energy fractions). Synchronous (cheap).

#include <QString>
#include <QWidget>
#include <optional>

#include "strutt/model/model.h"
#include "strutt/scene/scene.h"
#include "strutt/ui/plots/exportable_view.h"

class QTableWidget;

namespace strutt::ui {

class ModesView : public QWidget, public ExportableView {
    Q_OBJECT

public:
    explicit ModesView(QWidget* parent = nullptr);

    /// Recomputes for scene. A Hill scene or an invalid scene shows a message instead.
    void setScene(const strutt::Scene& scene);

    [[nodiscard]] const std::optional<strutt::ModalData>& modalData() const { return m_modes; }
    [[nodiscard]] QString message() const { return m_message; }
    /// The frequency table (mode, type, frequency, omega, mesh energy, shape components).
    [[nodiscard]] QTableWidget* table() const { return m_table; }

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

    strutt::Scene m_scene;
    std::optional<strutt::ModalData> m_modes;
    QString m_message = QStringLiteral("No scene");
    QTableWidget* m_table = nullptr;
    QWidget* m_canvas = nullptr;
};

}  // namespace strutt::ui
