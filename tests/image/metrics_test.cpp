#include "radiant/image/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "test_films.h"

using namespace radiant;
using radiant::test::asymmetric_film;
using radiant::test::constant_film;

TEST(Metrics, IdenticalImagesHaveNoError) {
  const Film a = asymmetric_film(4, 3);
  EXPECT_EQ(rmse(a, a), 0.0);
  EXPECT_EQ(mean_relative_error(a, a), 0.0);
  EXPECT_EQ(psnr(a, a), std::numeric_limits<double>::infinity());
}

TEST(Metrics, RmseOfAConstantOffsetIsTheOffset) {
  const Film a = asymmetric_film(4, 3);
  Film b = a;
  for (Rgb& p : b.pixels()) p += Rgb(0.25f);  // exactly representable in every channel
  EXPECT_NEAR(rmse(a, b), 0.25, 1e-7);
  EXPECT_NEAR(rmse(b, a), 0.25, 1e-7);
}

TEST(Metrics, RmseOfOneWrongChannelFollowsTheClosedForm) {
  // One channel of one pixel off by d among N pixels: rmse = d / sqrt(3N).
  const Film a = constant_film(5, 2, Rgb(0.5f));
  Film b = a;
  b.at(3, 1).g += 2.0f;
  EXPECT_NEAR(rmse(a, b), 2.0 / std::sqrt(30.0), 1e-12);
}

TEST(Metrics, PsnrOfAKnownMeanSquaredError) {
  // An offset of 0.1 everywhere: MSE = 0.01, so PSNR = 10 log10(1 / 0.01) = 20 dB.
  const Film a = constant_film(3, 3, Rgb(0.5f));
  const Film b = constant_film(3, 3, Rgb(0.4f));
  EXPECT_NEAR(psnr(a, b), 20.0, 1e-5);
  EXPECT_NEAR(psnr(a, b, 2.0), 20.0 + 20.0 * std::log10(2.0), 1e-5);
}

TEST(Metrics, MeanRelativeErrorDividesByTheReference) {
  const Film reference = constant_film(2, 2, {1.0f, 2.0f, 0.0f});
  const Film test = constant_film(2, 2, {1.5f, 2.0f, 0.25f});
  // Channels: 0.5/(1+e), 0/(2+e), 0.25/(0+e), averaged over the three channels.
  EXPECT_NEAR(mean_relative_error(test, reference, 0.5), (0.5 / 1.5 + 0 + 0.25 / 0.5) / 3, 1e-7);
  EXPECT_NEAR(mean_relative_error(test, reference), (0.5 / 1.01 + 0 + 0.25 / 0.01) / 3, 1e-6);
}

TEST(Metrics, MeanLuminanceUsesRec709Weights) {
  Film film(2, 1);
  film.at(0, 0) = {1, 0, 0};
  film.at(1, 0) = {0, 0, 1};
  EXPECT_NEAR(mean_luminance(film), (0.2126 + 0.0722) / 2, 1e-7);
  EXPECT_NEAR(mean_luminance(constant_film(3, 3, Rgb(0.5f))), 0.5, 1e-7);
}

TEST(Metrics, RegionMeanAveragesOnlyTheRectangle) {
  const Film film = asymmetric_film(4, 3);  // red grows with x, green with y
  const Rgb mean = region_mean(film, {.x = 1, .y = 1, .width = 2, .height = 2});
  EXPECT_NEAR(mean.r, (0.2 + 0.3) / 2, 1e-6);
  EXPECT_NEAR(mean.g, (0.5 + 0.75) / 2, 1e-6);
  EXPECT_NEAR(mean.b, (11.0 + 12.0 + 21.0 + 22.0) / 4 / 64, 1e-6);
  EXPECT_EQ(region_mean(film, {.x = 3, .y = 2, .width = 1, .height = 1}), film.at(3, 2));
}

TEST(Metrics, RegionOutsideTheImageOrEmptyThrows) {
  const Film film = asymmetric_film(4, 3);
  EXPECT_THROW(region_mean(film, {.x = 3, .y = 0, .width = 2, .height = 1}), std::invalid_argument);
  EXPECT_THROW(region_mean(film, {.x = -1, .y = 0, .width = 2, .height = 1}), std::invalid_argument);
  EXPECT_THROW(region_mean(film, {.x = 0, .y = 0, .width = 0, .height = 1}), std::invalid_argument);
}

TEST(Metrics, SizeMismatchThrows) {
  const Film a(4, 3), b(3, 4);
  EXPECT_THROW(rmse(a, b), std::invalid_argument);
  EXPECT_THROW(mean_relative_error(a, b), std::invalid_argument);
  EXPECT_THROW(psnr(a, b), std::invalid_argument);
  EXPECT_THROW(rmse(Film(), Film()), std::invalid_argument);
  EXPECT_THROW(mean_luminance(Film()), std::invalid_argument);
}

TEST(Metrics, NonFiniteValuesPropagate) {
  const Film a = constant_film(2, 2, Rgb(0.5f));
  Film b = a;
  b.at(0, 0).r = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isnan(rmse(a, b)));
}
