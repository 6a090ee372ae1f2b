#include <gtest/gtest.h>

#include <cmath>

#include "airspace_sim/surveillance/traffic_picture.h"
#include "airspace_sim/world/world.h"
#include "test_sectors.h"

namespace atc {
namespace {

std::vector<std::vector<TrackReport>> fly_truth(const std::shared_ptr<const Sector>& sector, int steps) {
  World w(sector, 4);
  std::vector<std::vector<TrackReport>> truth;
  for (int k = 0; k < steps && !w.finished(); ++k) {
    truth.push_back(w.truth_reports());
    w.advance();
  }
  return truth;
}

TEST(Surveillance, PerfectModelShowsTheTruth) {
  auto sector = testing::shipped("B");
  TrafficPicture pic(sector->routes(), SurveillanceModel{}, 1, 12.0);
  for (const auto& t : fly_truth(sector, 50)) {
    pic.update(t.front().step, t);
    ASSERT_EQ(pic.tracks().size(), t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_EQ(pic.tracks()[i].position_m, t[i].position_m);
      EXPECT_EQ(pic.tracks()[i].tas_mps, t[i].tas_mps);
    }
  }
}

TEST(Surveillance, PositionAndSpeedErrorsHaveTheConfiguredSpread) {
  auto sector = testing::shipped("B");
  SurveillanceModel m;
  m.position_sigma_m = 500.0;
  m.speed_sigma_mps = 3.0;
  TrafficPicture pic(sector->routes(), m, 1, 12.0);
  double sum_a = 0, ss_a = 0, ss_v = 0;
  int n = 0;
  for (const auto& t : fly_truth(sector, 150)) {
    pic.update(t.front().step, t);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double ea = pic.tracks()[i].along_track_m - t[i].along_track_m;
      sum_a += ea;
      ss_a += ea * ea;
      ss_v += std::pow(pic.tracks()[i].tas_mps - t[i].tas_mps, 2);
      ++n;
    }
  }
  ASSERT_GT(n, 500);
  EXPECT_NEAR(sum_a / n, 0.0, 4 * 500.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(ss_a / n), 500.0, 50.0);
  EXPECT_NEAR(std::sqrt(ss_v / n), 3.0, 0.3);
}

TEST(Surveillance, LossDropsTheConfiguredShareAndTracksCoast) {
  auto sector = testing::shipped("B");
  SurveillanceModel m;
  m.loss_probability = 0.3;
  TrafficPicture pic(sector->routes(), m, 1, 12.0);
  long reports = 0;
  for (const auto& t : fly_truth(sector, 150)) {
    pic.update(t.front().step, t);
    reports += static_cast<long>(t.size());
    for (const TrackReport& shown : pic.tracks()) {
      // A coasted track is where dead reckoning puts it: on its route.
      const Route& r = sector->routes().route(shown.route);
      EXPECT_NEAR((shown.position_m - r.position_at(shown.along_track_m)).norm(), 0.0, 1e-6);
    }
  }
  EXPECT_NEAR(static_cast<double>(pic.reports_lost()) / static_cast<double>(reports), 0.3, 0.04);
}

TEST(Surveillance, DelayShowsTheReportOfEarlierUpdates) {
  auto sector = testing::shipped("B");
  SurveillanceModel m;
  m.delay_updates = 2;
  TrafficPicture pic(sector->routes(), m, 1, 12.0);
  const auto truth = fly_truth(sector, 20);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    pic.update(static_cast<std::int64_t>(k), truth[k]);
    for (const TrackReport& shown : pic.tracks()) EXPECT_EQ(shown.step, static_cast<std::int64_t>(k) - 2);
    if (k < 2) {
      EXPECT_TRUE(pic.tracks().empty());
    }
  }
}

TEST(Surveillance, ErrorsAreAFunctionOfSeedAircraftAndStepOnly) {
  auto sector = testing::shipped("B");
  SurveillanceModel m;
  m.position_sigma_m = 300.0;
  m.loss_probability = 0.2;
  const auto truth = fly_truth(sector, 60);
  TrafficPicture a(sector->routes(), m, 7, 12.0), b(sector->routes(), m, 7, 12.0), c(sector->routes(), m, 8, 12.0);
  bool differs = false;
  for (const auto& t : truth) {
    a.update(t.front().step, t);
    b.update(t.front().step, t);
    c.update(t.front().step, t);
    ASSERT_EQ(a.tracks().size(), b.tracks().size());
    for (std::size_t i = 0; i < a.tracks().size(); ++i) EXPECT_EQ(a.tracks()[i].position_m, b.tracks()[i].position_m);
    differs = differs || a.tracks().size() != c.tracks().size() ||
              (!c.tracks().empty() && a.tracks()[0].position_m != c.tracks()[0].position_m);
  }
  EXPECT_TRUE(differs);
}

TEST(Surveillance, PropertiesParseAndBadOnesAreNamed) {
  const SurveillanceModel m = surveillance_from_properties(
      {{"atc.surveillance.position_sigma_m", "150"}, {"atc.surveillance.loss_probability", "0.05"},
       {"atc.surveillance.delay_updates", "1"}, {"dds.other", "x"}});
  EXPECT_EQ(m.position_sigma_m, 150.0);
  EXPECT_EQ(m.loss_probability, 0.05);
  EXPECT_EQ(m.delay_updates, 1);
  EXPECT_EQ(surveillance_from_properties(surveillance_to_properties(m)), m);
  for (auto [name, value] : std::vector<std::pair<std::string, std::string>>{
           {"atc.surveillance.loss_probability", "1.5"},
           {"atc.surveillance.position_sigma_m", "abc"},
           {"atc.surveillance.delay_updates", "0.5"},
           {"atc.surveillance.jitter", "1"}}) {
    try {
      surveillance_from_properties({{name, value}});
      ADD_FAILURE() << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace atc
