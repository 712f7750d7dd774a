#include "plots/chart_ticks.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace strutt::ui::detail {
namespace {

const QChar kMinus(0x2212);

QString withMinus(QString s) {
    if (s.startsWith(QLatin1Char('-'))) s[0] = kMinus;
    return s;
}

QString superscript(int n) {
    static const char16_t digits[] = {0x2070, 0x00b9, 0x00b2, 0x00b3, 0x2074,
                                      0x2075, 0x2076, 0x2077, 0x2078, 0x2079};
    QString out;
    if (n < 0) out += QChar(0x207b);
    for (QChar c : QString::number(std::abs(n))) out += QChar(digits[c.unicode() - u'0']);
    return out;
}

/// m × 10^k for |v| = m * 10^k.
QString scientific(double v) {
    const double a = std::abs(v);
    const int k = static_cast<int>(std::floor(std::log10(a) + 1e-9));
    const QString mant = QString::number(a / std::pow(10.0, k), 'g', 3);
    const QString s = (mant == QLatin1String("1") ? QString() : mant + QChar(0x00d7)) +
                      QStringLiteral("10") + superscript(k);
    return v < 0 ? kMinus + s : s;
}

/// The next 1-2-5 step after `step`.
double nextStep(double step) {
    const double e = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double m = step / e;
    if (m < 1.5) return 2 * e;
    if (m < 3.5) return 5 * e;
    return 10 * e;
}

/// The smallest 1-2-5 step >= s.
double stepAtLeast(double s) {
    const double e = std::pow(10.0, std::floor(std::log10(s)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * e >= s * (1 - 1e-12)) return m * e;
    return 10 * e;
}

}  // namespace

TickValues niceTicks(double lo, double hi, double length, double minSpacing, double gap,
                     const std::function<double(const QString&)>& labelExtent) {
    TickValues out;
    const double span = hi - lo;
    if (!(span > 0) || !(length > 0) || !std::isfinite(span)) return out;
    double step = stepAtLeast(span * std::max(minSpacing, 1.0) / length);
    for (int attempt = 0; attempt < 40; ++attempt, step = nextStep(step)) {
        TickValues t;
        const double first = std::ceil(lo / step - 1e-9);
        const double last = std::floor(hi / step + 1e-9);
        if (!(last - first <= 1000)) continue;
        // An integer counter: first + 1 == first for |first| > 2^53.
        const int n = static_cast<int>(last - first);
        for (int i = 0; i <= n; ++i) {
            double v = (first + i) * step;
            if (std::abs(v) < 1e-9 * step) v = 0.0;
            t.values.push_back(v);
            t.labels.push_back(formatAxisValue(v, step));
        }
        const double spacing = step / span * length;
        bool fits = true;
        for (std::size_t k = 1; k < t.labels.size() && fits; ++k)
            fits = spacing >= 0.5 * (labelExtent(t.labels[k - 1]) + labelExtent(t.labels[k])) + gap;
        if (fits) return t;
    }
    return out;
}

ScaleTicks symlogTicks(double lowest, double highest, double s0,
                       const std::function<double(double)>& position, double minSpacing,
                       double minorSpan) {
    ScaleTicks out;
    std::vector<double> accepted{0.0};
    auto fits = [&](double v) {
        return std::all_of(accepted.begin(), accepted.end(), [&](double a) {
            return std::abs(position(a) - position(v)) >= minSpacing;
        });
    };
    const int kBottom = static_cast<int>(std::floor(std::log10(s0))) - 1;
    struct Side {
        double sign;
        double end;  // |extreme| of that side
        int top;     // largest decade inside
    };
    std::vector<Side> sides;
    for (const auto& [sign, end] : {std::pair{1.0, highest}, std::pair{-1.0, -lowest}})
        if (end > 0.0) sides.push_back({sign, end, static_cast<int>(std::floor(std::log10(end) + 1e-12))});
    if (sides.empty()) {
        out.major = accepted;
        return out;
    }
    const Side& big = *std::max_element(sides.begin(), sides.end(),
                                        [](const Side& a, const Side& b) { return a.end < b.end; });
    auto decade = [](const Side& s, int k) { return s.sign * std::pow(10.0, k); };
    int stride = 1;
    while (stride < 12 && big.top - stride >= kBottom &&
           std::abs(position(decade(big, big.top)) - position(decade(big, big.top - stride))) < minSpacing)
        ++stride;
    std::vector<std::pair<const Side*, int>> labelled;  // decades with a label
    for (const Side& side : sides)
        for (int k = side.top; k >= kBottom; k -= stride) {
            if (!fits(decade(side, k))) break;
            accepted.push_back(decade(side, k));
            labelled.emplace_back(&side, k);
        }
    if (stride == 1) {
        auto isLabelled = [&](const Side* s, int k) {
            return std::any_of(labelled.begin(), labelled.end(),
                               [&](const auto& l) { return l.first == s && l.second == k; });
        };
        for (double m : {5.0, 2.0})
            for (const auto& [side, k] : std::vector(labelled)) {
                const bool upperDone = k + 1 > side->top || isLabelled(side, k + 1);
                const double v = side->sign * m * std::pow(10.0, k);
                if (upperDone && m * std::pow(10.0, k) <= side->end * (1 + 1e-12) && fits(v)) accepted.push_back(v);
            }
    }
    for (const Side& side : sides)
        for (int k = kBottom; k <= side.top; ++k) {
            const double span = std::abs(position(decade(side, k + 1)) - position(decade(side, k)));
            if (span < minorSpan) continue;
            for (int m = 2; m <= 9; ++m)
                if (m * std::pow(10.0, k) <= side.end) out.minor.push_back(side.sign * m * std::pow(10.0, k));
        }
    std::sort(accepted.begin(), accepted.end());
    out.major = accepted;
    return out;
}

QString formatAxisValue(double v, double step) {
    if (v == 0.0) return QStringLiteral("0");
    const double a = std::abs(step);
    if (a < 1e-4 || std::abs(v) >= 1e6) return scientific(v);
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(a) - 1e-9)));
    return withMinus(QString::number(v, 'f', decimals));
}

QString formatScaleValue(double v) {
    if (v == 0.0) return QStringLiteral("0");
    const double a = std::abs(v);
    if (a < 1e-3 || a >= 1e4) return scientific(v);
    return withMinus(QString::number(v, 'g', 3));
}

QString formatDecade(int k) {
    if (k == 0) return QStringLiteral("1");
    if (k == 1) return QStringLiteral("10");
    return QStringLiteral("1e%1").arg(k);
}

TickValues decadeTicks(double lo, double hi, double length, double spacing) {
    TickValues tv;
    const int first = static_cast<int>(std::ceil(lo - 1e-9)), last = static_cast<int>(std::floor(hi + 1e-9));
    const int span = std::max(0, last - first);
    const int step = std::max(1, static_cast<int>(std::ceil(span / std::max(1.0, length / spacing))));
    for (int k = first; k <= last; k += step) {
        tv.values.push_back(std::pow(10.0, k));
        tv.labels.push_back(formatDecade(k));
    }
    return tv;
}

}  // namespace strutt::ui::detail
