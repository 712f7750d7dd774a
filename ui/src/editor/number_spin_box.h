#pragma once
// A QDoubleSpinBox for any finite double, shown in its shortest exact form: no rounding to a
// fixed number of decimals and no clamping to a small range, so that every value of a scene
// file shows unchanged and a wrong value reaches validate() to be named. Private to strutt_ui.

#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QRegularExpression>
#include <QString>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "strutt/scene/number_text.h"

namespace strutt::ui {

/// Shortest text that reads back as the same double ('.' decimal point, any locale).
inline QString numberText(double value) {
    if (!std::isfinite(value)) return QStringLiteral("nan");
    return QString::fromStdString(shortestNumberText(value));
}

/// Parses '.' or ',' decimals and exponents; nullopt for anything else.
inline std::optional<double> parseNumber(QString text) {
    text = text.trimmed().replace(QLatin1Char(','), QLatin1Char('.'));
    if (text.isEmpty()) return std::nullopt;
    const std::string s = text.toStdString();
    double value = 0.0;
    const char* begin = s.data();
    if (*begin == '+') ++begin;
    const auto result = std::from_chars(begin, s.data() + s.size(), value);
    if (result.ec != std::errc() || result.ptr != s.data() + s.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

/// A spin box for any finite double, shown in the shortest exact form (2.98e+08, 0.28): no
/// rounding to a fixed number of decimals and no clamping to a small range, so that every
/// value of a scene file shows unchanged and a wrong value reaches validate() to be named.
class NumberSpinBox final : public QDoubleSpinBox {
public:
    explicit NumberSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
        setDecimals(323);  // no rounding by QDoubleSpinBox
        setRange(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
        setKeyboardTracking(false);
        setAccelerated(true);
        setMinimumWidth(96);
    }

    /// Show at most this many significant digits (0: the shortest exact text). The value stays
    /// exact: the shown text reads back as the value it was made from, not as its rounding.
    void setDisplayDigits(int digits) {
        m_digits = digits;
        setValue(value());  // re-show
        lineEdit()->setText(textFromValue(value()));
    }

    [[nodiscard]] QString textFromValue(double value) const override {
        if (m_digits > 0 && std::isfinite(value)) {
            const QString shortest = numberText(value);
            const QString rounded = numberText(QString::number(value, 'g', m_digits).toDouble());
            return rounded.size() < shortest.size() ? rounded : shortest;
        }
        return numberText(value);
    }
    [[nodiscard]] double valueFromText(const QString& text) const override {
        if (m_digits > 0 && text.trimmed() == textFromValue(value())) return value();
        return parseNumber(text).value_or(value());
    }
    QValidator::State validate(QString& text, int& /*pos*/) const override {
        if (parseNumber(text)) return QValidator::Acceptable;
        // Partial input while typing: "", "-", "1e", "0,"
        static const QRegularExpression partial(QStringLiteral("^[+-]?[0-9]*[.,]?[0-9]*([eE][+-]?[0-9]*)?$"));
        return partial.match(text.trimmed()).hasMatch() ? QValidator::Intermediate
                                                        : QValidator::Invalid;
    }
    [[nodiscard]] QSize sizeHint() const override {
        QSize size = QDoubleSpinBox::sizeHint();
        size.setWidth(std::min(size.width(), 130));
        return size;
    }
    [[nodiscard]] QSize minimumSizeHint() const override {
        QSize size = QDoubleSpinBox::minimumSizeHint();
        size.setWidth(std::min(size.width(), 96));
        return size;
    }

private:
    int m_digits = 0;
};

}  // namespace strutt::ui
