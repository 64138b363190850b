// Descriptive statistics of a sweep point: known answers for mean, spread, median and the
// Student-t interval; non-finite values left out; too few values give NaN rather than a made-up
// spread. Needs slam_core only.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "harness/report/SampleSummary.h"

namespace slamsim::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SampleSummaryTest, EvenCountKnownAnswers) {
  const SampleSummary s = summarize({3.0, 1.0, 4.0, 2.0});  // unsorted on purpose
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  // Sum of squared deviations is 5, over n - 1 = 3 (sample, not population, deviation).
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(5.0 / 3.0));
  // Even count: the mean of the two middle values.
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  // t(0.975, 3 dof) = 3.1824, times the standard error std / sqrt(4).
  const double half = 3.1824 * std::sqrt(5.0 / 3.0) / 2.0;
  EXPECT_NEAR(s.ci95_low, 2.5 - half, 1e-9);
  EXPECT_NEAR(s.ci95_high, 2.5 + half, 1e-9);
}

TEST(SampleSummaryTest, OddCountMedianIsTheMiddleValue) {
  const SampleSummary s = summarize({10.0, -2.0, 7.0, 1.0, 3.0});
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.min, -2.0);
  EXPECT_DOUBLE_EQ(s.max, 10.0);
  EXPECT_DOUBLE_EQ(s.mean, 19.0 / 5.0);
}

TEST(SampleSummaryTest, NonFiniteValuesAreLeftOutAndNotCounted) {
  // A run that produced NaN (e.g. no poses to compare) must not poison the point's statistics.
  const SampleSummary s = summarize({1.0, kNaN, 3.0, kInf, -kInf});
  EXPECT_EQ(s.n, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.0));
  // Two values: t with 1 dof.
  const double half = 12.7062 * std::sqrt(2.0) / std::sqrt(2.0);
  EXPECT_NEAR(s.ci95_low, 2.0 - half, 1e-9);
  EXPECT_NEAR(s.ci95_high, 2.0 + half, 1e-9);
}

TEST(SampleSummaryTest, SingleValueHasNoSpreadOrInterval) {
  // One run says nothing about the spread; NaN keeps a 0 from looking like a perfect result.
  const SampleSummary s = summarize({7.5});
  EXPECT_EQ(s.n, 1u);
  EXPECT_DOUBLE_EQ(s.mean, 7.5);
  EXPECT_DOUBLE_EQ(s.median, 7.5);
  EXPECT_DOUBLE_EQ(s.min, 7.5);
  EXPECT_DOUBLE_EQ(s.max, 7.5);
  EXPECT_TRUE(std::isnan(s.std));
  EXPECT_TRUE(std::isnan(s.ci95_low));
  EXPECT_TRUE(std::isnan(s.ci95_high));
}

TEST(SampleSummaryTest, OnlyNonFiniteValuesCountAsOne) {
  // NaN dropped, so a single finite value remains: the n < 2 rule applies after filtering.
  const SampleSummary s = summarize({kNaN, 4.0, kNaN});
  EXPECT_EQ(s.n, 1u);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_TRUE(std::isnan(s.std));
}

TEST(SampleSummaryTest, EmptyGivesZeroCountAndNoNumbers) {
  // A point where every run failed: n = 0, and no figure that could pass for a measurement.
  for (const std::vector<double>& values : {std::vector<double>{}, std::vector<double>{kNaN}}) {
    const SampleSummary s = summarize(values);
    EXPECT_EQ(s.n, 0u);
    EXPECT_FALSE(std::isfinite(s.mean));
    EXPECT_FALSE(std::isfinite(s.std));
    EXPECT_FALSE(std::isfinite(s.ci95_low));
    EXPECT_FALSE(std::isfinite(s.ci95_high));
  }
}

TEST(SampleSummaryTest, IdenticalValuesHaveZeroSpread) {
  // The deterministic case (same result for every seed): a zero-width interval, not NaN.
  const SampleSummary s = summarize({0.25, 0.25, 0.25});
  EXPECT_EQ(s.n, 3u);
  EXPECT_DOUBLE_EQ(s.std, 0.0);
  EXPECT_DOUBLE_EQ(s.ci95_low, 0.25);
  EXPECT_DOUBLE_EQ(s.ci95_high, 0.25);
}

TEST(StudentT975Test, MatchesTabulatedValues) {
  // Standard t-table, two-sided 95 %.
  EXPECT_NEAR(studentT975(1), 12.7062, 1e-4);
  EXPECT_NEAR(studentT975(2), 4.3027, 1e-4);
  EXPECT_NEAR(studentT975(4), 2.7764, 1e-4);
  EXPECT_NEAR(studentT975(10), 2.2281, 1e-4);
  EXPECT_NEAR(studentT975(30), 2.0423, 1e-4);
}

TEST(StudentT975Test, ExpansionBeyondTheTableMatchesTabulatedValues) {
  EXPECT_NEAR(studentT975(40), 2.0211, 1e-3);
  EXPECT_NEAR(studentT975(60), 2.0003, 1e-3);
  EXPECT_NEAR(studentT975(120), 1.9799, 1e-3);
  EXPECT_NEAR(studentT975(1000), 1.9623, 1e-3);
}

TEST(StudentT975Test, DecreasesTowardsTheNormalQuantile) {
  // No jump where the table hands over to the expansion, and never below the normal quantile.
  double previous = studentT975(1);
  for (size_t dof = 2; dof <= 200; ++dof) {
    const double t = studentT975(dof);
    EXPECT_LT(t, previous) << "dof " << dof;
    EXPECT_GT(t, 1.959963985) << "dof " << dof;
    previous = t;
  }
  EXPECT_NEAR(studentT975(31), 2.0395, 1e-3);
  EXPECT_NEAR(studentT975(1000000), 1.96, 1e-4);
}

}  // namespace
}  // namespace slamsim::harness
