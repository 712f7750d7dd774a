#include "plots/decimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace strutt::ui::detail {

QVector<QPointF> decimateMinMax(const QVector<double>& x, const QVector<double>& y, double x0, double x1,
                                int columns) {
    const qsizetype n = std::min(x.size(), y.size());
    QVector<QPointF> out;
    if (n == 0) return out;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // First point at or after x0, last at or before x1, widened by one either side. NaN in x
    // breaks the ordering that lower_bound needs, so gaps are marked in y only by the callers;
    // a NaN x is treated as a gap here and the search falls back to a scan.
    qsizetype begin = 0, end = n;
    const bool sorted = std::is_sorted(x.begin(), x.begin() + n);
    if (sorted) {
        begin = std::lower_bound(x.begin(), x.begin() + n, x0) - x.begin();
        end = std::upper_bound(x.begin(), x.begin() + n, x1) - x.begin();
        begin = std::max<qsizetype>(0, begin - 1);
        end = std::min<qsizetype>(n, end + 1);
    }
    const qsizetype count = end - begin;
    columns = std::max(1, columns);
    out.reserve(static_cast<qsizetype>(std::min<long long>(count, 4LL * columns + 8)));
    const bool whole = !sorted || count <= 4LL * columns || !(x1 > x0);
    bool gap = false;
    auto push = [&](double px, double py) {
        if (!std::isfinite(px) || !std::isfinite(py)) {
            if (!out.isEmpty() && !gap) out.push_back(QPointF(nan, nan));
            gap = true;
            return;
        }
        out.push_back(QPointF(px, py));
        gap = false;
    };
    if (whole) {
        for (qsizetype i = begin; i < end; ++i) push(x[i], y[i]);
        return out;
    }
    const double width = (x1 - x0) / columns;
    qsizetype i = begin;
    while (i < end) {
        if (!std::isfinite(y[i]) || !std::isfinite(x[i])) {
            push(nan, nan);
            ++i;
            continue;
        }
        const double column = std::floor((x[i] - x0) / width);
        qsizetype j = i, lo = i, hi = i;
        while (j < end && std::isfinite(y[j]) && std::floor((x[j] - x0) / width) == column) {
            if (y[j] < y[lo]) lo = j;
            if (y[j] > y[hi]) hi = j;
            ++j;
        }
        const qsizetype last = j - 1;
        qsizetype keep[4] = {i, std::min(lo, hi), std::max(lo, hi), last};
        qsizetype previous = -1;
        for (qsizetype k : keep) {
            if (k == previous) continue;
            push(x[k], y[k]);
            previous = k;
        }
        i = j;
    }
    return out;
}

}  // namespace strutt::ui::detail
