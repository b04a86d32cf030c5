#pragma once
// Shared by the libFuzzer targets: the round-trip comparison of two JSON documents a writer produced.
//
// Round trips are compared in file units (the JSON the writer produces), not in memory: a value stored in
// radians and written in degrees may move by an ulp on the way (x / k * k != x for some x), so an angle is
// allowed kUlps units in the last place of difference, every other value and every key must be identical.

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gs::fuzz {

inline constexpr double kUlps = 4.0;

inline bool closeNumbers(double a, double b)
{
    if (a == b)
        return true;
    const double scale = std::max(std::abs(a), std::abs(b));
    return std::abs(a - b) <= kUlps * scale * 2.220446049250313e-16;
}

inline bool sameJson(const QJsonValue& a, const QJsonValue& b)
{
    if (a.type() != b.type())
        return false;
    switch (a.type()) {
    case QJsonValue::Double: return closeNumbers(a.toDouble(), b.toDouble());
    case QJsonValue::Array: {
        const QJsonArray x = a.toArray(), y = b.toArray();
        if (x.size() != y.size())
            return false;
        for (qsizetype i = 0; i < x.size(); ++i)
            if (!sameJson(x[i], y[i]))
                return false;
        return true;
    }
    case QJsonValue::Object: {
        const QJsonObject x = a.toObject(), y = b.toObject();
        if (x.keys() != y.keys())
            return false;
        for (auto it = x.begin(); it != x.end(); ++it)
            if (!sameJson(it.value(), y.value(it.key())))
                return false;
        return true;
    }
    default: return a == b;
    }
}

/// Aborts (a finding) with both documents when they differ.
inline void requireSame(const QJsonObject& first, const QJsonObject& second, const char* what)
{
    if (sameJson(first, second))
        return;
    std::fprintf(stderr, "%s: the round trip changed the value\n--- first write:\n%s\n--- second write:\n%s\n", what,
                 QJsonDocument(first).toJson().constData(), QJsonDocument(second).toJson().constData());
    std::abort();
}

[[noreturn]] inline void finding(const char* what, const QString& detail)
{
    std::fprintf(stderr, "%s: %s\n", what, qPrintable(detail));
    std::abort();
}

}  // namespace gs::fuzz
