#include "strutt/ui/plots/plot_view.h"

#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QMenu>
#include <QMouseEvent>
#include <QRubberBand>
#include <QWheelEvent>
#include <cmath>

#include "plots/chart_ticks.h"
#include "plots/plot_chart.h"
#include "plots/plot_style.h"

namespace strutt::ui {
namespace {

constexpr double kZoomPerNotch = 0.85;

QString defaultReadout(const detail::PlotChart& chart, QPointF v) {
    auto number = [](double x) { return detail::formatScaleValue(x); };
    const QString xs = chart.axisX()->spec().categories.isEmpty() ? number(v.x()) : QString();
    return QStringLiteral("%1 = %2\n%3 = %4")
        .arg(chart.axisX()->spec().label, xs, chart.axisY()->spec().label, number(v.y()));
}

}  // namespace

PlotView::PlotView(QWidget* parent) : QChartView(parent) {
    setRenderHint(QPainter::Antialiasing);
    setRubberBand(QChartView::NoRubberBand);
    setMouseTracking(true);
    setMinimumSize(320, 220);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setFrameShape(QFrame::NoFrame);
    m_readout = defaultReadout;
}

PlotView::~PlotView() = default;

void PlotView::setPlotChart(detail::PlotChart* chart, bool keepZoom) {
    detail::PlotChart* old = m_chart;
    const bool sameHome = keepZoom && old != nullptr && chart != nullptr && !old->isMessage() && !chart->isMessage() &&
                          old->axisX()->homeMin() == chart->axisX()->homeMin() &&
                          old->axisX()->homeMax() == chart->axisX()->homeMax() &&
                          old->axisY()->homeMin() == chart->axisY()->homeMin() &&
                          old->axisY()->homeMax() == chart->axisY()->homeMax();
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    if (sameHome) x0 = old->axisX()->min(), x1 = old->axisX()->max(), y0 = old->axisY()->min(), y1 = old->axisY()->max();
    m_readoutText = nullptr;
    m_readoutBox = nullptr;
    m_chart = chart;
    setChart(chart);
    delete old;
    if (sameHome) {
        chart->axisX()->setRange(x0, x1);
        chart->axisY()->setRange(y0, y1);
    }
    if (chart != nullptr) {
        m_readoutBox = new QGraphicsRectItem(chart);
        m_readoutBox->setBrush(QColor(255, 255, 255, 225));
        m_readoutBox->setPen(QPen(QColor(170, 170, 170), 1.0));
        m_readoutBox->setZValue(7);
        m_readoutText = new QGraphicsSimpleTextItem(chart);
        m_readoutText->setFont(detail::plotFont(detail::kPlotLegendPt));
        m_readoutText->setZValue(8);
        hideReadout();
    }
}

QString PlotView::readoutText() const { return m_readoutString; }

QPointF PlotView::valueAt(QPointF viewportPos) const {
    if (m_chart == nullptr) return {};
    return m_chart->toValue(m_chart->mapFromScene(mapToScene(viewportPos.toPoint())));
}

QPointF PlotView::positionOf(QPointF value) const {
    if (m_chart == nullptr) return {};
    return mapFromScene(m_chart->mapToScene(m_chart->toPixel(value.x(), value.y())));
}

bool PlotView::inPlot(QPointF viewportPos) const {
    if (m_chart == nullptr || m_chart->isMessage()) return false;
    return m_chart->plotArea().contains(m_chart->mapFromScene(mapToScene(viewportPos.toPoint())));
}

void PlotView::resetZoom() {
    if (m_chart == nullptr) return;
    m_chart->resetZoom();
    emit zoomChanged();
}

void PlotView::copyImage() { QApplication::clipboard()->setImage(grab().toImage()); }

void PlotView::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || m_chart == nullptr || m_chart->isMessage()) {
        QGraphicsView::mousePressEvent(event);
        return;
    }
    m_pressed = true;
    m_panning = false;
    m_banding = (event->modifiers() & Qt::ShiftModifier) != 0;
    m_pressPos = m_lastPos = event->position();
    event->accept();
}

void PlotView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    if (m_pressed && (event->buttons() & Qt::LeftButton)) {
        if (!m_panning && (pos - m_pressPos).manhattanLength() >= QApplication::startDragDistance()) {
            m_panning = true;
            if (m_banding) {
                if (m_band == nullptr) m_band = new QRubberBand(QRubberBand::Rectangle, viewport());
                m_band->show();
            } else {
                setCursor(Qt::ClosedHandCursor);
            }
        }
        if (m_panning && m_banding) {
            m_band->setGeometry(QRectF(m_pressPos, pos).normalized().toRect());
        } else if (m_panning) {
            const QPointF d = pos - m_lastPos;
            m_chart->scroll(-d.x(), d.y());
            m_lastPos = pos;
            emit zoomChanged();
        }
        hideReadout();
        event->accept();
        return;
    }
    if (inPlot(pos)) {
        showReadout(pos);
        emit hovered(valueAt(pos));
    } else {
        hideReadout();
    }
    QGraphicsView::mouseMoveEvent(event);
}

void PlotView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !m_pressed) {
        QGraphicsView::mouseReleaseEvent(event);
        return;
    }
    const bool moved = m_panning, band = m_banding;
    m_pressed = m_panning = m_banding = false;
    unsetCursor();
    event->accept();
    if (moved && band) {
        m_band->hide();
        const QRectF r = QRectF(m_pressPos, event->position()).normalized();
        if (r.width() >= 4 && r.height() >= 4) {
            const QPointF a = m_chart->mapFromScene(mapToScene(r.topLeft().toPoint()));
            const QPointF b = m_chart->mapFromScene(mapToScene(r.bottomRight().toPoint()));
            m_chart->zoomIn(QRectF(a, b).normalized().intersected(m_chart->plotArea()));
            emit zoomChanged();
        }
        return;
    }
    if (moved) return;
    if (inPlot(event->position())) emit picked(valueAt(event->position()));
}

void PlotView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        resetZoom();
        event->accept();
        return;
    }
    QGraphicsView::mouseDoubleClickEvent(event);
}

void PlotView::wheelEvent(QWheelEvent* event) {
    const QPoint delta = event->angleDelta();
    const int notches = delta.y() != 0 ? delta.y() : delta.x();
    if (notches == 0 || m_chart == nullptr || m_chart->isMessage()) {
        event->ignore();
        return;
    }
    QPointF pos = m_chart->mapFromScene(mapToScene(event->position().toPoint()));
    if (!m_chart->plotArea().contains(pos)) pos = m_chart->plotArea().center();
    const double f = std::pow(kZoomPerNotch, notches / 120.0);
    m_chart->zoomAbout(pos, f, !(event->modifiers() & Qt::ShiftModifier), !(event->modifiers() & Qt::ControlModifier));
    emit zoomChanged();
    event->accept();
}

void PlotView::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    QAction* reset = menu.addAction(tr("Reset zoom"), this, &PlotView::resetZoom);
    reset->setShortcut(QKeySequence(tr("Ctrl+0")));
    reset->setEnabled(m_chart != nullptr && !m_chart->isMessage());
    menu.addAction(tr("Copy image"), this, &PlotView::copyImage);
    menu.addAction(tr("Export…"), this, &PlotView::exportRequested);
    menu.exec(event->globalPos());
}

void PlotView::leaveEvent(QEvent* event) {
    hideReadout();
    QChartView::leaveEvent(event);
}

void PlotView::showReadout(QPointF viewportPos) {
    if (m_chart == nullptr || m_readoutText == nullptr || !m_readout) return;
    m_readoutString = m_readout(*m_chart, valueAt(viewportPos));
    if (m_readoutString.isEmpty()) return hideReadout();
    m_readoutText->setText(m_readoutString);
    const QPointF at = m_chart->mapFromScene(mapToScene(viewportPos.toPoint()));
    const QRectF pa = m_chart->plotArea();
    const QSizeF size = m_readoutText->boundingRect().size();
    // Beside the cursor, flipped to stay inside the plot.
    QPointF top(at.x() + 14, at.y() + 14);
    if (top.x() + size.width() + 4 > pa.right()) top.setX(at.x() - 14 - size.width());
    if (top.y() + size.height() + 4 > pa.bottom()) top.setY(at.y() - 14 - size.height());
    m_readoutText->setPos(top);
    m_readoutBox->setRect(QRectF(top, size).adjusted(-4, -3, 4, 3));
    m_readoutText->show();
    m_readoutBox->show();
}

void PlotView::hideReadout() {
    m_readoutString.clear();
    if (m_readoutText != nullptr) m_readoutText->hide();
    if (m_readoutBox != nullptr) m_readoutBox->hide();
}

}  // namespace strutt::ui
