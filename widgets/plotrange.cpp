#include "plotrange.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

QCPRange paddedRange(std::initializer_list<const QVector<double>*> data, std::initializer_list<double> extra,
                     double padFraction)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const QVector<double>* v : data)
        for (double x : *v)
            if (std::isfinite(x)) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
    for (double x : extra) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
    if (!std::isfinite(lo) || !std::isfinite(hi))
        return QCPRange(-1.0, 1.0);
    const double span = hi - lo;
    const double pad = span > 0.0 ? padFraction * span : std::max(1.0, std::abs(hi) * 0.1);
    return QCPRange(lo - pad, hi + pad);
}

}  // namespace gs
