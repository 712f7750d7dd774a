#pragma once
// A note written on a plot (issue #13: zeros need a reason on the picture itself): word-wrapped
// grey text on a white box in the upper part of a chart's plot area, kept there on resize.

#include <QChart>
#include <QFontMetricsF>
#include <QGraphicsItem>
#include <QPainter>
#include <QString>

#include "plots/plot_style.h"

namespace strutt::ui::detail {

class PlotNoteItem : public QGraphicsItem {
public:
    PlotNoteItem(QChart* chart, QString text) : QGraphicsItem(chart), m_chart(chart), m_text(std::move(text)) {
        setZValue(6);
        QObject::connect(chart, &QChart::plotAreaChanged, chart, [this] {
            prepareGeometryChange();
            update();
        });
    }
    [[nodiscard]] const QString& text() const { return m_text; }
    /// 80 % of the plot's width, three text lines high, a fifth of the way down.
    [[nodiscard]] QRectF box() const {
        const QRectF pa = m_chart->plotArea();
        const double h = 3 * QFontMetricsF(plotFont()).height();
        return {pa.left() + 0.1 * pa.width(), pa.top() + 0.2 * pa.height(), 0.8 * pa.width(), h};
    }
    QRectF boundingRect() const override { return box(); }
    void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override {
        const QRectF b = box();
        p->save();
        p->setPen(Qt::NoPen);
        p->setBrush(QColor(255, 255, 255, 230));
        p->drawRect(b);
        p->setFont(plotFont());
        p->setPen(QColor(90, 90, 90));
        p->drawText(b, Qt::AlignCenter | Qt::TextWordWrap, m_text);
        p->restore();
    }

private:
    QChart* m_chart;
    QString m_text;
};

}  // namespace strutt::ui::detail
