// Case files as the file layer reads them, and the problem the problem layer builds from them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "TestData.hpp"
#include "io/SuiteFile.hpp"
#include "problem/InputError.hpp"

namespace cdpr {
namespace {

// The problem of a case written to a temporary file from the text after its "robot" field (the
// shipped planar robot, named by its whole path).
ExtremaProblem problemFromText(const std::string& tag, const std::string& afterRobot) {
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("test-" + tag + "-" + std::to_string(::getpid()) + ".json"))
                               .string();
  std::ofstream(file) << "{\"robot\": \"" + test::dataPath("robots/planar4.json") + afterRobot;
  const ExtremaProblem p = buildProblem(loadCase(file));
  std::filesystem::remove(file);
  return p;
}

TEST(CaseFile, ReadsEveryField) {
  const CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-L0-0.01-1kg.json"));
  EXPECT_EQ(c.robot.cableCount(), 4);
  EXPECT_EQ(c.robot.cables[2].youngModulus, 5e6);
  EXPECT_EQ(c.robot.mass, 1.0);
  EXPECT_EQ(c.pose, Eigen::Vector3d(0.0, -0.2, 0.0));
  ASSERT_EQ(c.closure.size(), 1u);
  EXPECT_EQ(c.closure[0].cable, 0);
  EXPECT_EQ(c.closure[0].kind, ClosureKind::Fz);
  EXPECT_EQ(c.closure[0].value, -20.0);
  ASSERT_EQ(c.uncertainty.size(), 4u);
  EXPECT_EQ(c.uncertainty[3].kind, ParameterKind::L0);
  EXPECT_EQ(c.uncertainty[3].form, ParameterUncertainty::Form::PlusMinus);
  EXPECT_EQ(c.uncertainty[3].a, 0.01);
  // The box the problem layer builds: L0 of model.md's table +- 1 cm.
  const ExtremaProblem p = buildProblem(c);
  ASSERT_EQ(p.box.size(), 4);
  EXPECT_NEAR(p.box[0].nominal, 1.393880437, 1e-8);
  EXPECT_NEAR(p.box[2].nominal, 1.152156067, 1e-8);
  EXPECT_NEAR(p.box[0].upper - p.box[0].lower, 0.02, 1e-15);
  EXPECT_EQ(p.box.column(0), 0);
}

TEST(CaseFile, TheBoxFollowsTheOrderTheKindsAreWrittenIn) {
  const ExtremaProblem p = problemFromText(
      "order", R"(", "pose": {"x": 0, "z": -0.2}, "ik_closure": [{"cable": 1, "Fz": -20}],
      "uncertainty": {"external_wrench": {"range": [[-1, 1], [-2, 2], [-0.1, 0.1]]},
                      "L0": [null, {"plus_minus": 0.001}, null, null],
                      "platform_mass": {"relative": [-0.1, 0.1]},
                      "E": [{"relative": [-0.2, 0]}, null, null, null]}})");
  ASSERT_EQ(p.box.size(), 6);
  const std::vector<ParameterKind> kinds{ParameterKind::ExternalWrench, ParameterKind::L0,
                                         ParameterKind::PlatformMass, ParameterKind::E};
  EXPECT_EQ(p.box.kinds(), kinds);
  EXPECT_EQ(p.box[1].kind, ParameterKind::ExternalWrench);
  EXPECT_EQ(p.box[1].cable, 1);
  EXPECT_EQ(p.box[1].lower, -2.0);
  EXPECT_EQ(p.box[3].kind, ParameterKind::L0);
  EXPECT_EQ(p.box[3].cable, 1);
  EXPECT_EQ(p.box[4].kind, ParameterKind::PlatformMass);
  EXPECT_NEAR(p.box[4].lower, 0.9 * p.robot.mass, 1e-15);
  EXPECT_EQ(p.box[5].kind, ParameterKind::E);
  EXPECT_EQ(p.box[5].cable, 0);
}

TEST(CaseFile, PointKindsGiveEveryCoordinateOfEveryPointInTurn) {
  const ExtremaProblem p = problemFromText(
      "points", R"(", "pose": {"x": 0, "z": -0.2}, "ik_closure": [{"cable": 1, "Fz": -20}],
      "uncertainty": {"attachments": [null, {"offset": [[-0.001, 0.002], [0, 0.003]]}, null, null],
                      "winches": {"plus_minus": 0.001},
                      "center_of_mass": {"plus_minus": 0.002},
                      "linear_density": {"relative": [-0.05, 0.1]}}})");
  ASSERT_EQ(p.box.size(), 2 + 8 + 2 + 4);
  // Attachment 2, platform frame: its x then its z (a planar point has no y).
  EXPECT_EQ(p.box[0].kind, ParameterKind::Attachments);
  EXPECT_EQ(p.box[0].cable, 1);
  EXPECT_EQ(p.box[0].component, 0);
  EXPECT_NEAR(p.box[0].lower, 0.25 - 0.001, 1e-15);
  EXPECT_NEAR(p.box[1].upper, -0.25 + 0.003, 1e-15);
  EXPECT_EQ(p.box[1].component, 2);
  // Winch 3 is (1, -1): coordinates 2 + 4 and 2 + 5.
  EXPECT_EQ(p.box[6].kind, ParameterKind::Winches);
  EXPECT_EQ(p.box[6].cable, 2);
  EXPECT_NEAR(p.box[6].nominal, 1.0, 0);
  EXPECT_NEAR(p.box[7].lower, -1.001, 1e-15);
  EXPECT_EQ(p.box[10].kind, ParameterKind::CenterOfMass);
  EXPECT_NEAR(p.box[11].upper, 0.002, 1e-15);
  EXPECT_EQ(p.box[15].kind, ParameterKind::LinearDensity);
  EXPECT_NEAR(p.box[15].upper, 1.1 * p.robot.cables[3].linearDensity, 1e-15);
}

class BadCase : public ::testing::Test {
 protected:
  // Writes a case to a temporary file (naming the shipped robot by its whole path) and loads it.
  std::string messageOf(const std::string& text) {
    const std::string file = (std::filesystem::temp_directory_path() /
                              ("test-bad-case-" + std::to_string(::getpid()) + ".json"))
                                 .string();
    std::ofstream(file) << text;
    std::string message;
    try {
      buildProblem(loadCase(file));
    } catch (const InputError& e) {
      message = e.what();
    }
    std::filesystem::remove(file);
    return message;
  }
  const std::string head = "{\"robot\": \"" + test::dataPath("robots/planar4.json") +
                           "\", \"pose\": {\"x\": 0, \"z\": -0.2},";
};

TEST_F(BadCase, NamesTheFileTheFieldAndTheProblem) {
  std::string m = messageOf(head + R"("ik_closure": [{"cable": 1, "Fz": -20}], "colour": 1})");
  EXPECT_NE(m.find("test-bad-case-"), std::string::npos) << m;
  EXPECT_NE(m.find("colour"), std::string::npos) << m;
  m = messageOf(head + R"("ik_closure": []})");
  EXPECT_NE(m.find("closure needs 1 entries, found 0"), std::string::npos) << m;
  m = messageOf(head + R"("ik_closure": [{"cable": 9, "Fz": -20}]})");
  EXPECT_NE(m.find("cable"), std::string::npos) << m;
  m = messageOf(
      head +
      R"("ik_closure": [{"cable": 1, "Fz": -20}], "uncertainty": {"E": {"relative": [-1.5, 0]}}})");
  EXPECT_NE(m.find("above -1"), std::string::npos) << m;
  // A bound that becomes unphysical only once the nominal lengths are known: the problem layer.
  m = messageOf(
      head +
      R"("ik_closure": [{"cable": 1, "Fz": -20}], "uncertainty": {"L0": {"plus_minus": 5}}})");
  EXPECT_NE(m.find("lower bound of L0 of cable 1 is not positive"), std::string::npos) << m;
  EXPECT_NE(m.find("uncertainty.L0"), std::string::npos) << m;
  // A planar point has two coordinates: one pair each.
  m = messageOf(head + R"("ik_closure": [{"cable": 1, "Fz": -20}],
      "uncertainty": {"winches": [null, {"offset": [[0, 1], [0, 1], [0, 1]]}, null, null]}})");
  EXPECT_NE(m.find("uncertainty.winches[1].offset"), std::string::npos) << m;
  m = messageOf(head + R"("ik_closure": [{"cable": 1, "Fz": -20}],
      "uncertainty": {"linear_density": {"relative": [-1, 0]}}})");
  EXPECT_NE(m.find("above -1"), std::string::npos) << m;
  m = messageOf(head + R"("ik_closure": [{"cable": 1, "Fz": -20}],
      "uncertainty": {"center_of_mass": {"plus_minus": -0.1}}})");
  EXPECT_NE(m.find("uncertainty.center_of_mass.plus_minus"), std::string::npos) << m;
}

TEST(SuiteFile, ReadsThePaperSuite) {
  const Suite s = loadSuite(test::dataPath("suites/paper.json"));
  EXPECT_EQ(s.name, "paper");
  ASSERT_EQ(s.cases.size(), 9u);
  EXPECT_EQ(s.cases[0].name, "paper-nitrile-1kg");
}

}  // namespace
}  // namespace cdpr
