#include "plots/plot_axis.h"

#include <QChart>
#include <QFontMetricsF>
#include <QSet>
#include <QSignalBlocker>
#include <cmath>

#include "plots/plot_style.h"

namespace strutt::ui::detail {

TickAxis::TickAxis(AxisSpec spec, Qt::Orientation orientation, QObject* parent)
    : QCategoryAxis(parent), m_spec(std::move(spec)), m_orientation(orientation) {
    setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    styleAxis(*this);
    setTitleText(plainText(m_spec.label));
    setTruncateLabels(false);
    connect(this, &QCategoryAxis::rangeChanged, this, [this] { rebuild(); });
}

void TickAxis::install(QChart& chart) {
    m_chart = &chart;
    chart.addAxis(this, m_orientation == Qt::Horizontal ? Qt::AlignBottom : Qt::AlignLeft);
    connect(&chart, &QChart::plotAreaChanged, this, [this] { rebuild(); });
    rebuild();
}

void TickAxis::setData(const Extent& data) {
    setHome(data);
    resetRange();
}

void TickAxis::setHome(const Extent& data) { axisRange(data, m_spec, m_home0, m_home1); }

void TickAxis::resetRange() {
    setRange(m_home0, m_home1);
    rebuild();
}

double TickAxis::toAxis(double v) const { return m_spec.log ? std::log10(v) : v; }
double TickAxis::fromAxis(double a) const { return m_spec.log ? std::pow(10.0, a) : a; }
bool TickAxis::accepts(double v) const { return std::isfinite(v) && (!m_spec.log || v > 0); }

void TickAxis::rebuild() {
    if (m_rebuilding) return;
    const double lo = min(), hi = max();
    double length = 400;
    if (m_chart != nullptr && m_chart->plotArea().width() > 1)
        length = m_orientation == Qt::Horizontal ? m_chart->plotArea().width() : m_chart->plotArea().height();
    // Labels change the plot's size by a pixel or two; the ticks only by a new range or length.
    if (lo == m_built0 && hi == m_built1 && std::abs(length - m_builtLength) < 2.0) return;
    m_rebuilding = true;
    const QFontMetricsF fm(labelsFont());
    const double h = fm.height();
    TickValues tv;
    if (!m_spec.categories.isEmpty()) {
        for (int i = 0; i < m_spec.categories.size(); ++i) {
            if (i + 1.0 < lo - 1e-9 || i + 1.0 > hi + 1e-9) continue;
            tv.values.push_back(i + 1.0);
            tv.labels.push_back(m_spec.categories[i]);
        }
    } else if (m_spec.log) {
        tv = decadeTicks(lo, hi, length, m_orientation == Qt::Horizontal ? 60.0 : 2.5 * h);
    } else if (m_orientation == Qt::Horizontal) {
        tv = niceTicks(lo, hi, length, 50.0, 10.0, [&fm](const QString& l) { return fm.horizontalAdvance(l); });
    } else {
        tv = niceTicks(lo, hi, length, 2.5 * h, 0.6 * h, [h](const QString&) { return h; });
    }
    TickValues shown;
    {
        // Every remove / append / setStartValue emits categoriesChanged, and Qt Charts answers each
        // with a geometry update of the axis (its labels measured as rich text): the two axes of the
        // stability chart took 13 ms of GUI thread for a new chart, 3-5 ms with one announcement.
        const QSignalBlocker quiet(this);
        for (const QString& label : categoriesLabels()) remove(label);
        setStartValue(lo);
        QSet<QString> seen;
        for (std::size_t i = 0; i < tv.values.size(); ++i) {
            const double a = m_spec.log ? std::log10(tv.values[i]) : tv.values[i];
            // Category labels must be unique and their end values increasing and inside the range.
            if (a < lo - 1e-12 * std::abs(hi - lo) || a > hi + 1e-12 * std::abs(hi - lo) || seen.contains(tv.labels[i])) continue;
            if (!shown.values.empty() && a <= (m_spec.log ? std::log10(shown.values.back()) : shown.values.back())) continue;
            seen.insert(tv.labels[i]);
            append(tv.labels[i], std::clamp(a, lo, hi));
            shown.values.push_back(tv.values[i]);
            shown.labels.push_back(tv.labels[i]);
        }
    }
    emit categoriesChanged();
    // Appending never widens the range here (every value is inside it), but keep it exact.
    if (min() != lo || max() != hi) setRange(lo, hi);
    m_ticks = std::move(shown);
    m_built0 = lo;
    m_built1 = hi;
    m_builtLength = length;
    m_rebuilding = false;
}

}  // namespace strutt::ui::detail
