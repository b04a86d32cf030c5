#pragma once
// Per-solve wall times, summarised the same way by every benchmark: nearest-rank percentiles and the mean.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace bench {

class SolveTimes {
public:
    void add(double us) { m_us.push_back(us); }
    double count() const { return double(m_us.size()); }
    /// Nearest-rank percentile, p in (0, 1]. Sorts on first use after an add.
    double percentile(double p)
    {
        if (!m_sorted) {
            std::sort(m_us.begin(), m_us.end());
            m_sorted = true;
        }
        return m_us[std::min(m_us.size() - 1, size_t(std::ceil(p * count())) - 1)];
    }
    double mean() const { return std::accumulate(m_us.begin(), m_us.end(), 0.0) / count(); }

private:
    std::vector<double> m_us;
    bool m_sorted = false;
};

}  // namespace bench
