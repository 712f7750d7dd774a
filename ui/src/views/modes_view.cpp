#include "strutt/ui/views/modes_view.h"

#include <QHeaderView>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>

#include "plots/view_canvas.h"
#include "plots/view_plot.h"

namespace strutt::ui {
namespace {

using detail::AxisSpec;
using detail::Extent;
using detail::LegendItem;

const char* const kDofs[] = {"u", "x1", "y1", "x2", "y2"};

QString frequencyUnit(const Scene& scene) {
    return scene.units == Units::SI ? QStringLiteral("Hz") : QStringLiteral("1 / time unit");
}

QString formatFrequency(double f) { return QString::number(f, 'g', 6); }

}  // namespace

ModesView::ModesView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    m_table = new QTableWidget(splitter);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->setVisible(false);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_canvas = new detail::ViewCanvas([this](QPainter& p, const QRectF& r) { paintExport(p, r); }, splitter);
    splitter->addWidget(m_table);
    splitter->addWidget(m_canvas);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 3);
    layout->addWidget(splitter);
}

void ModesView::setScene(const Scene& scene) {
    m_scene = scene;
    m_modes.reset();
    m_message.clear();
    if (scene.model != ModelKind::GearPair) {
        m_message = QStringLiteral("Modes need a gear-pair scene (this is a Hill equation).");
    } else {
        try {
            m_modes = modalAnalysis(scene);
        } catch (const std::exception& e) {
            m_message = QStringLiteral("Cannot compute the modes: %1").arg(QString::fromStdString(e.what()));
        }
    }
    fillTable();
    emit resultChanged();
    m_canvas->update();
}

void ModesView::fillTable() {
    m_table->clear();
    QStringList headers{QStringLiteral("mode"), QStringLiteral("type"),
                        QStringLiteral("f (%1)").arg(frequencyUnit(m_scene)),
                        m_scene.units == Units::SI ? QStringLiteral("ω (rad/s)") : QStringLiteral("ω (rad / time unit)"),
                        QStringLiteral("mesh energy")};
    for (const char* d : kDofs) headers << QString::fromLatin1(d);
    m_table->setColumnCount(static_cast<int>(headers.size()));
    m_table->setHorizontalHeaderLabels(headers);
    if (!m_modes) {
        m_table->setRowCount(0);
        return;
    }
    const ModalData& md = *m_modes;
    const int n = static_cast<int>(md.frequency.size());
    m_table->setRowCount(n);
    for (int i = 0; i < n; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        auto set = [&](int column, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            item->setTextAlignment(column < 2 ? Qt::AlignCenter : Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(i, column, item);
        };
        set(0, QString::number(i + 1));
        set(1, md.rotational[ui] ? QStringLiteral("rotational") : QStringLiteral("translational"));
        set(2, formatFrequency(md.frequency[ui]));
        set(3, formatFrequency(md.omega[ui]));
        set(4, QStringLiteral("%1 %").arg(100.0 * md.meshEnergyFraction[ui], 0, 'f', 1));
        for (int d = 0; d < 5 && d < md.shapes.rows(); ++d) set(5 + d, QString::number(md.shapes(d, i), 'g', 4));
    }
    m_table->resizeColumnsToContents();
}

void ModesView::paintExport(QPainter& painter, const QRectF& target) const {
    if (!m_modes) {
        detail::paintMessage(painter, target, m_message);
        return;
    }
    const ModalData& md = *m_modes;
    const int modes = static_cast<int>(md.frequency.size());
    const int panels = modes + 1;
    const int columns = panels <= 4 ? 2 : 3;
    const int rows = (panels + columns - 1) / columns;
    const double w = target.width() / columns, h = target.height() / rows;
    painter.save();
    painter.fillRect(target, Qt::white);
    const QString unit = frequencyUnit(m_scene);
    const QColor positive(31, 119, 180), negative(214, 39, 40);
    for (int m = 0; m < modes; ++m) {
        const QRectF r(target.left() + (m % columns) * w, target.top() + (m / columns) * h, w, h);
        const auto um = static_cast<std::size_t>(m);
        double maxAbs = 0;
        for (int d = 0; d < md.shapes.rows(); ++d) maxAbs = std::max(maxAbs, std::abs(md.shapes(d, m)));
        if (!(maxAbs > 0)) maxAbs = 1;
        Extent ex, ey;
        ex.add(0.5);
        ex.add(5.5);
        ey.add(-1.0);
        ey.add(1.0);
        const QString title = QStringLiteral("mode %1 (%2): f = %3 %4")
                                  .arg(m + 1)
                                  .arg(md.rotational[um] ? QStringLiteral("rot.") : QStringLiteral("transl."))
                                  .arg(formatFrequency(md.frequency[um]), m_scene.units == Units::SI ? unit : QString());
        AxisSpec ax = detail::axis(QStringLiteral("degree of freedom"), false, false, true);
        for (const char* d : kDofs) ax.categories.push_back(QString::fromLatin1(d));
        const auto f = detail::paintFrame(painter, r, title, ax, ex,
                                          detail::axis(QStringLiteral("shape / max |shape|"), false, true, true), ey);
        painter.save();
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setFont(detail::plotFont(painter));
        const double slot = (f.px(1.0) - f.px(0.0)) * 0.6;
        for (int d = 0; d < md.shapes.rows() && d < 5; ++d) {
            const double v = md.shapes(d, m) / maxAbs;
            painter.setPen(Qt::NoPen);
            painter.setBrush(v >= 0 ? positive : negative);
            painter.drawRect(QRectF(QPointF(f.px(d + 1) - slot / 2, f.py(v)), QPointF(f.px(d + 1) + slot / 2, f.py(0.0))));
        }
        painter.drawText(QRectF(f.plot.left() + 4 * f.scale, f.plot.top() + 2 * f.scale, f.plot.width() - 8 * f.scale,
                                16 * f.scale),
                         Qt::AlignLeft | Qt::AlignVCenter,
                         QStringLiteral("mesh energy %1 %").arg(100.0 * md.meshEnergyFraction[um], 0, 'f', 1));
        painter.restore();
    }
    // Energy fractions.
    const QRectF r(target.left() + (modes % columns) * w, target.top() + (modes / columns) * h, w, h);
    Extent ex, ey;
    ex.add(0.5);
    ex.add(modes + 0.5);
    ey.add(0.0);
    ey.add(100.0);
    AxisSpec modeAxis = detail::axis(QStringLiteral("mode"), false, false, true);
    for (int m = 0; m < modes; ++m) modeAxis.categories.push_back(QString::number(m + 1));
    const auto f = detail::paintFrame(painter, r, QStringLiteral("Mesh strain energy fraction"), modeAxis, ex,
                                      detail::axis(QStringLiteral("k̄ δ² / ω² (%)"), false, true, true), ey);
    painter.save();
    const double slot = (f.px(1.0) - f.px(0.0)) * 0.6;
    for (int m = 0; m < modes; ++m) {
        const auto um = static_cast<std::size_t>(m);
        painter.setPen(Qt::NoPen);
        painter.setBrush(md.rotational[um] ? positive : QColor(150, 150, 150));
        const double v = 100.0 * md.meshEnergyFraction[um];
        painter.drawRect(QRectF(QPointF(f.px(m + 1) - slot / 2, f.py(v)), QPointF(f.px(m + 1) + slot / 2, f.py(0.0))));
        for (double yy = f.py(v); yy < f.py(0.0); yy += 4 * f.scale) f.noteDrawn(QPointF(f.px(m + 1), yy));
    }
    painter.restore();
    detail::drawLegend(painter, f,
                       {{QStringLiteral("rotational"), positive, LegendItem::Box},
                        {QStringLiteral("translational"), QColor(150, 150, 150), LegendItem::Box}});
    painter.restore();
}

QString ModesView::csvText() const {
    if (!m_modes) return {};
    using detail::csvNumber;
    const ModalData& md = *m_modes;
    QString s = QStringLiteral("mode,kind,frequency,omega,mesh_energy_fraction,u,x1,y1,x2,y2\n");
    for (std::size_t i = 0; i < md.frequency.size(); ++i) {
        s += QString::number(i + 1) + ',' + (md.rotational[i] ? QStringLiteral("rotational") : QStringLiteral("translational")) +
             ',' + csvNumber(md.frequency[i]) + ',' + csvNumber(md.omega[i]) + ',' + csvNumber(md.meshEnergyFraction[i]);
        for (int d = 0; d < 5; ++d)
            s += ',' + csvNumber(d < md.shapes.rows() ? md.shapes(d, static_cast<int>(i)) : 0.0);
        s += '\n';
    }
    return s;
}

}  // namespace strutt::ui
