#pragma once

// CHECK_NEAR(a, b, tol): |a − b| ≤ tol · max(1, |b|), with both values in the failure message
// (17 significant digits). For the measurement tests (model and command line).

#include <QString>
#include <QtTest>

#include <algorithm>
#include <cmath>

namespace lpgtest {

inline bool nearRel(double a, double b, double tol) {
    return std::fabs(a - b) <= tol * std::max(1.0, std::fabs(b));
}

inline QString gotExpected(double a, double b) {
    return QStringLiteral("got %1, expected %2").arg(a, 0, 'g', 17).arg(b, 0, 'g', 17);
}

} // namespace lpgtest

#define CHECK_NEAR(a, b, tol)                                                                      \
    do {                                                                                           \
        const double a_ = (a), b_ = (b);                                                           \
        QVERIFY2(lpgtest::nearRel(a_, b_, tol),                                                    \
                 qPrintable(QStringLiteral(#a ": ") + lpgtest::gotExpected(a_, b_)));              \
    } while (false)
