// The simulator's inputs: clear errors for a bad fleet file, --patch or fleet event.
#include <gtest/gtest.h>


#include "frontend/load.h"
#include "sim/geometry/local_frame.h"
#include "sim/runner/default_fleet.h"
#include "sim/runner/sim_inputs.h"
#include "tests/sim_scenarios/scenario_fixture.h"

namespace csl::sim_runner::testing {
namespace {

TEST(DefaultFleet, VehiclesStartThreeKilometresSouthWestOfTheMissionsCentreHeadingForIt) {
  SourceManager sources;
  Diagnostics diags;
  auto document = frontend::load(sources, example("fig5-constrained-concurrency.csl"), diags);
  ASSERT_TRUE(document) << diags.error_count();
  auto centre = centre_of_points(std::get<ast::MclDocument>(document->body));
  ASSERT_TRUE(centre);
  // The bounding box of the border (35.7, -120.79)-(35.7, -120.75) and the two points.
  EXPECT_DOUBLE_EQ(centre->lat, (35.7 + 35.725) / 2);
  EXPECT_DOUBLE_EQ(centre->lon, (-120.79 + -120.75) / 2);
  const std::vector<VehicleSpec> fleet = default_fleet(*centre, 3, std::nullopt);
  ASSERT_EQ(fleet.size(), 3u);
  const sim::LocalFrame frame(centre->lat, centre->lon, 0);
  for (const VehicleSpec& v : fleet) {
    const sim::Vec2 at = frame.to_local(v.position.lat, v.position.lon);
    EXPECT_LT(at.x(), 0) << v.id;  // west
    EXPECT_LT(at.y(), 0) << v.id;  // south
    EXPECT_NEAR(at.norm(), kDefaultFleetDistance, 50) << v.id;
    EXPECT_EQ(v.yaw_degrees, 45);
    EXPECT_EQ(v.params.speed, kDefaultSpeed);
  }
  EXPECT_EQ(fleet[2].id, "uav3");
  EXPECT_NEAR((frame.to_local(fleet[0].position.lat, fleet[0].position.lon) -
               frame.to_local(fleet[1].position.lat, fleet[1].position.lon))
                  .norm(),
              kDefaultFleetSpacing, 1);
}

TEST(DefaultFleet, ControllerWithoutPointsHasNoCentre) {
  EXPECT_FALSE(centre_of_points(ast::MclDocument{}));
}

TEST(SimInputs, FleetFileGivesIdsPositionsHeadingsAndSpeeds) {
  std::string error;
  auto fleet = read_fleet_file(example("fleets/three-uavs.xml"), std::nullopt, error);
  ASSERT_TRUE(fleet) << error;
  ASSERT_EQ(fleet->size(), 3u);
  EXPECT_EQ((*fleet)[2].id, "uav3");
  EXPECT_EQ((*fleet)[2].yaw_degrees, 180);
  EXPECT_EQ((*fleet)[2].params.speed, 22);
  EXPECT_NEAR((*fleet)[0].params.turn_radius, 100, 1e-9);
  EXPECT_NEAR((*fleet)[2].params.turn_radius, 121, 1e-9);  // (22/20)^2 x 100 m
  auto fixed = read_fleet_file(example("fleets/three-uavs.xml"), 80.0, error);
  EXPECT_EQ((*fixed)[2].params.turn_radius, 80);
}

TEST(SimInputs, BadFleetFileIsReportedWithItsLocation) {
  const test::TempDir dir("csl-bad-fleet");
  const std::filesystem::path path =
      dir.write("fleet.xml", "<Resource_State agent_ID=\"f\" send_time=\"0\">\n"
                             "  <RESOURCE agent_id=\"a\" status=\"idle\" lat=\"1\" />\n"
                             "</Resource_State>\n");
  std::string error;
  EXPECT_FALSE(read_fleet_file(path.string(), std::nullopt, error));
  EXPECT_NE(error.find(path.filename().string() + ":2"), std::string::npos) << error;
  EXPECT_NE(error.find("not a valid fleet file"), std::string::npos) << error;
  EXPECT_FALSE(read_fleet_file("/nonexistent/fleet.xml", std::nullopt, error));
  EXPECT_NE(error.find("/nonexistent/fleet.xml"), std::string::npos) << error;
}

// Every number that enters the fleet's state is in range, each error at its attribute:
// what made the position NaN (lat 91, velocity 1e-300, agent_id "") is refused.
TEST(SimInputs, FleetFileNumbersOutOfRangeAreRefusedAtTheirAttribute) {
  const test::TempDir dir("csl-range-fleet");
  const std::filesystem::path path =
      dir.write("fleet.xml", "<Resource_State agent_ID=\"f\" send_time=\"0\">\n"
                             "  <RESOURCE agent_id=\"a\" status=\"idle\" status_time=\"0\" "
                             "lat=\"91\" lon=\"0\" alt=\"0\" />\n"
                             "  <RESOURCE agent_id=\"b\" status=\"idle\" status_time=\"0\" "
                             "lat=\"0\" lon=\"0\" alt=\"0\" velocity=\"1e-300\" />\n"
                             "  <RESOURCE agent_id=\"\" status=\"idle\" status_time=\"0\" "
                             "lat=\"0\" lon=\"0\" alt=\"0\" />\n"
                             "</Resource_State>\n");
  std::string error;
  EXPECT_FALSE(read_fleet_file(path.string(), std::nullopt, error));
  const std::string file = path.filename().string();
  EXPECT_NE(error.find(file + ":2:56: error: lat=91 on <RESOURCE> is out of range; it must be in "
                              "[-90, 90]"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find(file + ":3:80: error: velocity=1e-300 on <RESOURCE> is out of range; it "
                              "must be in [1, 1000]"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find(file + ":4:13: error: agent_id on <RESOURCE> is empty"), std::string::npos)
      << error;
  EXPECT_FALSE(parse_vehicle_joins("60:uav3:91:-120.7:90", std::nullopt, error));
  EXPECT_FALSE(parse_vehicle_joins("60:uav3:35.7:-120.7:90:1e-300", std::nullopt, error));
  EXPECT_NE(error.find("SPEED m/s in [1, 1000]"), std::string::npos) << error;
}

TEST(SimInputs, BadPatchAndEventArgumentsSayWhatWasExpected) {
  std::string error;
  EXPECT_FALSE(parse_timed_patch("examples/fig8/1.xml", error));
  EXPECT_NE(error.find("expected T:FILE"), std::string::npos) << error;
  EXPECT_FALSE(parse_timed_patch("-3:" + example("fig8/1.xml"), error));
  EXPECT_NE(error.find("not a number of seconds"), std::string::npos) << error;
  EXPECT_FALSE(parse_timed_patch("10:/nonexistent.xml", error));
  EXPECT_NE(error.find("cannot open '/nonexistent.xml'"), std::string::npos) << error;
  auto ok = parse_timed_patch("12.5:" + example("fig8/2.xml"), error);
  ASSERT_TRUE(ok) << error;
  EXPECT_EQ(ok->time, 12.5);
  EXPECT_FALSE(parse_vehicle_leaves("60", error));
  EXPECT_FALSE(parse_vehicle_joins("60:uav3:35.7:-120.7", std::nullopt, error));
  EXPECT_NE(error.find("T:ID:LAT:LON:YAW"), std::string::npos) << error;
  auto join = parse_vehicle_joins("60:uav3:35.7:-120.7:90:25", std::nullopt, error);
  ASSERT_TRUE(join) << error;
  EXPECT_EQ(join->vehicle.params.speed, 25);
}

TEST(SimInputs, ATimedPatchFileThatCannotBeReadIsAnErrorNotAnEmptyPatch) {
  std::string error;
  // /proc/self/mem opens as a regular file and fails at its first read (EIO).
  EXPECT_FALSE(parse_timed_patch("1:/proc/self/mem", error));
  EXPECT_NE(error.find("--patch 1:/proc/self/mem: cannot read '/proc/self/mem'"), std::string::npos) << error;
  EXPECT_FALSE(parse_timed_patch("1:/", error));
  EXPECT_NE(error.find("'/' is not a regular file"), std::string::npos) << error;
}

TEST(SimInputs, CommandLineErrorsExitWithUsageOrRuntimeCodes) {
  ScenarioRun missing = run_sim_scenario("no-fleet", {"--until", "1"});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("--sim without --fleet places a default fleet near the mission"),
            std::string::npos)
      << missing.err;
  ScenarioRun bad_until = run_sim_scenario(
      "bad-until", {"--fleet", example("fleets/one-uav.xml"), "--until", "later"});
  EXPECT_EQ(bad_until.code, 2);
  ScenarioRun bad_patch = run_sim_scenario(
      "bad-patch", {"--fleet", example("fleets/one-uav.xml"), "--until", "1", "--patch", "x"});
  EXPECT_EQ(bad_patch.code, 1);
  EXPECT_NE(bad_patch.err.find("expected T:FILE"), std::string::npos) << bad_patch.err;
  ScenarioRun tiny_radius = run_sim_scenario(
      "tiny-radius",
      {"--fleet", example("fleets/one-uav.xml"), "--until", "1", "--turn-radius", "1e-300"});
  EXPECT_EQ(tiny_radius.code, 2);
  EXPECT_NE(tiny_radius.err.find("--turn-radius"), std::string::npos) << tiny_radius.err;
}

}  // namespace
}  // namespace csl::sim_runner::testing
