#pragma once
// A plain widget that paints with a view's export painting, so the screen shows exactly what
// PNG / SVG export writes.

#include <QPaintEvent>
#include <QPainter>
#include <QWidget>
#include <functional>
#include <utility>

namespace strutt::ui::detail {

class ViewCanvas : public QWidget {
public:
    using PaintFunction = std::function<void(QPainter&, const QRectF&)>;
    ViewCanvas(PaintFunction paint, QWidget* parent = nullptr) : QWidget(parent), m_paint(std::move(paint)) {
        setMinimumSize(320, 220);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter painter(this);
        m_paint(painter, QRectF(rect()));
    }

private:
    PaintFunction m_paint;
};

}  // namespace strutt::ui::detail
