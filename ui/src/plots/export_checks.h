#pragma once
// Shared by the chart export (chart_export.cpp) and the result-view export
// (exportable_view.cpp): what picture sizes are drawn and how a failure is reported.

#include <QSize>
#include <QString>
#include <cmath>

namespace strutt::ui::detail {

/// Larger pictures are refused rather than attempted (about 1.6 GB as RGB32).
constexpr long long kMaxExportPixels = 400LL * 1000 * 1000;

inline bool fail(QString* error, const QString& message) {
    if (error != nullptr) *error = message;
    return false;
}

/// Empty string when a picture of size s at dpi can be drawn, else the reason.
inline QString checkExportSize(QSize s, double dpi) {
    if (s.width() <= 0 || s.height() <= 0)
        return QStringLiteral("image size %1 x %2 is empty").arg(s.width()).arg(s.height());
    if (static_cast<long long>(s.width()) * s.height() > kMaxExportPixels)
        return QStringLiteral("image size %1 x %2 is too large").arg(s.width()).arg(s.height());
    if (!(dpi > 0) || !std::isfinite(dpi)) return QStringLiteral("resolution %1 dpi is not positive").arg(dpi);
    return {};
}

}  // namespace strutt::ui::detail
