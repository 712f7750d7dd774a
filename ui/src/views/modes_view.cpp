#include "strutt/ui/views/modes_view.h"

#include <QGridLayout>
#include <QHeaderView>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>

#include "plots/plot_bars.h"
#include "plots/plot_chart.h"
#include "plots/plot_panels.h"
#include "strutt/ui/plots/plot_view.h"

namespace strutt::ui {
namespace {

using detail::AxisSpec;
using detail::Extent;
using detail::LegendItem;
using detail::PlotChart;

const QColor kPositive(31, 119, 180), kNegative(214, 39, 40), kTranslational(150, 150, 150);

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
    auto* panels = new QWidget(splitter);
    m_grid = new QGridLayout(panels);
    m_grid->setContentsMargins(0, 0, 0, 0);
    m_grid->setSpacing(0);
    for (int i = 0; i < kMaxPanels; ++i) {
        auto* view = new PlotView(panels);
        view->setMinimumSize(100, 80);  // six panels fit a 900 x 600 window at 200 % (issue #13)
        view->setReadout([this, i](const PlotChart&, QPointF v) { return readout(i, v); });
        m_plots.push_back(view);
    }
    splitter->addWidget(m_table);
    splitter->addWidget(panels);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 3);
    layout->addWidget(splitter);
    m_plots[0]->setPlotChart(new PlotChart(m_message));
    arrange();
}

ModesView::~ModesView() = default;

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
    // Only the data changed: the zoom stays where the home ranges stay.
    for (int i = 0; i < kMaxPanels; ++i) m_plots[static_cast<std::size_t>(i)]->setPlotChart(buildChart(i).release(), true);
    arrange();
    for (PlotView* view : m_plots) detail::settle(view);
    emit resultChanged();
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

int ModesView::columns() const {
    const int n = panelCount();
    return n == 1 ? 1 : n <= 4 ? 2 : 3;
}

int ModesView::panelCount() const {
    if (!m_modes) return 1;
    return std::min(kMaxPanels, static_cast<int>(m_modes->frequency.size()) + 1);
}

void ModesView::arrange() {
    while (m_grid->count() > 0) delete m_grid->takeAt(0);
    const int n = panelCount(), c = columns();
    for (int i = 0; i < kMaxPanels; ++i) {
        m_plots[static_cast<std::size_t>(i)]->setVisible(i < n);
        if (i < n) m_grid->addWidget(m_plots[static_cast<std::size_t>(i)], i / c, i % c);
    }
    for (int k = 0; k < 3; ++k) {
        m_grid->setColumnStretch(k, k < c ? 1 : 0);
        m_grid->setRowStretch(k, k < (n + c - 1) / c ? 1 : 0);
    }
    m_grid->activate();  // now: a grab right after setScene (--screenshot) shows the new layout
}

std::unique_ptr<PlotChart> ModesView::buildChart(int i) const {
    if (!m_modes) return std::make_unique<PlotChart>(i == 0 ? m_message : QString());
    const ModalData& md = *m_modes;
    const int modes = std::min(kMaxPanels - 1, static_cast<int>(md.frequency.size()));
    if (i < 0 || i > modes) return std::make_unique<PlotChart>(QString());
    if (i < modes) {
        const auto um = static_cast<std::size_t>(i);
        double maxAbs = 0;
        for (int d = 0; d < md.shapes.rows(); ++d) maxAbs = std::max(maxAbs, std::abs(md.shapes(d, i)));
        if (!(maxAbs > 0)) maxAbs = 1;
        Extent ex, ey;
        ex.add(0.5);
        ex.add(5.5);
        ey.add(-1.0);
        ey.add(1.0);
        const QString title = QStringLiteral("mode %1 (%2): f = %3 %4")
                                  .arg(i + 1)
                                  .arg(md.rotational[um] ? QStringLiteral("rot.") : QStringLiteral("transl."))
                                  .arg(formatFrequency(md.frequency[um]),
                                       m_scene.units == Units::SI ? frequencyUnit(m_scene) : QString())
                                  .trimmed();
        AxisSpec ax = detail::axis(QStringLiteral("degree of freedom"), false, false, true);
        for (const char* d : kDofs) ax.categories.push_back(QString::fromLatin1(d));
        auto chart = std::make_unique<PlotChart>(title, ax, ex,
                                                 detail::axis(QStringLiteral("shape / max |shape|"), false, true, true), ey);
        // Sign colours: the positive and the negative components in their own stacked sets.
        detail::BarGroup positive{{}, kPositive}, negative{{}, kNegative};
        for (int d = 0; d < 5; ++d) {
            const double v = d < md.shapes.rows() ? md.shapes(d, i) / maxAbs : 0.0;
            positive.values.push_back(v >= 0 ? v : 0.0);
            negative.values.push_back(v < 0 ? v : 0.0);
        }
        detail::addBars(*chart, {positive, negative}, true, 0.6);
        detail::addCornerText(*chart, QStringLiteral("mesh energy %1 %").arg(100.0 * md.meshEnergyFraction[um], 0, 'f', 1));
        detail::fitTitles(*chart);
        return chart;
    }
    // Energy fractions.
    Extent ex, ey;
    ex.add(0.5);
    ex.add(modes + 0.5);
    ey.add(0.0);
    ey.add(100.0);
    AxisSpec modeAxis = detail::axis(QStringLiteral("mode"), false, false, true);
    for (int m = 0; m < modes; ++m) modeAxis.categories.push_back(QString::number(m + 1));
    auto chart = std::make_unique<PlotChart>(QStringLiteral("Mesh strain energy fraction"), modeAxis, ex,
                                             detail::axis(QStringLiteral("k̄ δ² / ω² (%)"), false, true, true), ey);
    detail::BarGroup rotational{{}, kPositive}, translational{{}, kTranslational};
    for (int m = 0; m < modes; ++m) {
        const auto um = static_cast<std::size_t>(m);
        const double v = 100.0 * md.meshEnergyFraction[um];
        rotational.values.push_back(md.rotational[um] ? v : 0.0);
        translational.values.push_back(md.rotational[um] ? 0.0 : v);
    }
    detail::addBars(*chart, {rotational, translational}, true, 0.6);
    chart->setLegendItems({{QStringLiteral("rotational"), kPositive, LegendItem::Box},
                           {QStringLiteral("translational"), kTranslational, LegendItem::Box}});
    detail::fitTitles(*chart);
    return chart;
}

QString ModesView::readout(int panel, QPointF v) const {
    if (!m_modes) return {};
    const ModalData& md = *m_modes;
    const int modes = std::min(kMaxPanels - 1, static_cast<int>(md.frequency.size()));
    const int k = static_cast<int>(std::lround(v.x())) - 1;
    if (panel < modes) {
        if (k < 0 || k >= 5 || k >= md.shapes.rows()) return {};
        return QStringLiteral("mode %1, %2: shape %3").arg(panel + 1).arg(QString::fromLatin1(kDofs[k]))
            .arg(QString::number(md.shapes(k, panel), 'g', 4));
    }
    if (k < 0 || k >= modes) return {};
    const auto uk = static_cast<std::size_t>(k);
    return QStringLiteral("mode %1 (%2)\nmesh energy %3 %").arg(k + 1)
        .arg(md.rotational[uk] ? QStringLiteral("rotational") : QStringLiteral("translational"))
        .arg(100.0 * md.meshEnergyFraction[uk], 0, 'f', 2);
}

void ModesView::paintExport(QPainter& painter, const QRectF& target) const {
    const int n = panelCount(), c = columns(), rows = (n + c - 1) / c;
    std::vector<std::unique_ptr<PlotChart>> charts;
    std::vector<detail::PlotPanel> panels;
    const double w = target.width() / c, h = target.height() / rows;
    painter.save();
    painter.fillRect(target, Qt::white);
    for (int i = 0; i < n; ++i) {
        charts.push_back(buildChart(i));
        detail::copyZoom(m_plots[static_cast<std::size_t>(i)], *charts.back());
        const QRectF r(target.left() + (i % c) * w, target.top() + (i / c) * h, w, h);
        panels.push_back({r, charts.back().get(), i % c});
    }
    detail::paintPanels(painter, panels);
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
