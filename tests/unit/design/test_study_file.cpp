// The design-study loader: benches/studies/design_tiny.yaml loads as written; a design outside the
// bounds, a constraint naming an unknown parameter, a topology other than the paper's, an unknown
// robot key, an unknown module or algorithm: InputError naming the key and what is allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>

#include <unistd.h>

#include "inpipe/config/design_study.hpp"
#include "inpipe/core/error.hpp"

namespace {

using namespace inpipe;
namespace fs = std::filesystem;

const std::string kStudies = std::string(INPIPE_SOURCE_DIR) + "/benches/studies";

std::string tiny_text() {
  std::ifstream in(kStudies + "/design_tiny.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// design_tiny.yaml's text with its two relative paths made absolute, so that a copy loads the same
// from a scratch folder (never written into benches/studies, which other tests and the fuzz
// replay list while they run).
std::string absolute_paths(std::string t) {
  const std::string root = INPIPE_SOURCE_DIR;
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"base_robot: ../../robots/", "base_robot: " + root + "/robots/"},
                                 {"sweep: design_sweep_", "sweep: " + kStudies + "/design_sweep_"}}) {
    const std::size_t at = t.find(from);
    if (at != std::string::npos) t.replace(at, from.size(), to);
  }
  return t;
}

// Loads `text` (design_tiny.yaml's, edited) as a study file in a scratch folder.
config::DesignStudy load_text(const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("inpipe_test_design_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "study.yaml";
  {
    std::ofstream o(p);
    o << absolute_paths(text);
  }
  try {
    config::DesignStudy st = config::load_design_study_file(p.string());
    fs::remove_all(dir);
    return st;
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
}

void expect_error(const std::string& text, const std::string& key, const std::string& what) {
  try {
    load_text(text);
    FAIL() << "no InputError for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string t = tiny_text();
  const std::size_t at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return t.replace(at, from.size(), to);
}

TEST(DesignStudyFile, TheTinyStudyLoads) {
  const config::DesignStudy st = config::load_design_study_file(kStudies + "/design_tiny.yaml");
  EXPECT_EQ(st.name, "design_tiny");
  ASSERT_EQ(st.parameters.size(), 2u);
  EXPECT_EQ(st.parameters[0].key, "spring.stiffness");
  EXPECT_DOUBLE_EQ(st.parameters[0].base, 3.0);  // the paper's 3 N/mm, in the study's unit
  EXPECT_DOUBLE_EQ(st.parameters[0].lower_si, 2000.0);
  EXPECT_EQ(st.constraints.size(), 6u);
  EXPECT_EQ(st.objective.sweep.obstacles.size(), 1u);
  EXPECT_EQ(st.objective.sweep.seeds, 2);
}

TEST(DesignStudyFile, ADesignOutsideTheBounds) {
  expect_error(tiny_text() + "designs:\n  - {spring.stiffness: 6}\n", "designs[0].spring.stiffness",
               "outside the parameter's bounds [2, 5] N/mm");
}

TEST(DesignStudyFile, AConstraintNamingAnUnknownParameter) {
  expect_error(replaced("parameter: spring.stiffness, max: 4.5", "parameter: spring.t, max: 4.5"),
               "constraints[5].parameter", "is not a parameter of this study; its parameters: spring.stiffness, wheel.friction");
}

TEST(DesignStudyFile, ATopologyTheStabilizerCannotHandle) {
  expect_error(replaced("arms_per_ring: 3", "arms_per_ring: 4"), "topology.arms_per_ring", "must be 3");
  expect_error(replaced("rings: 1", "rings: 2"), "topology.rings", "must be 1");
  // A base robot of another topology (robots/designed/two_ring_3x2.yaml) is refused too.
  expect_error(replaced("base_robot: ../../robots/smartcrawler.yaml", "base_robot: ../../robots/designed/two_ring_3x2.yaml"),
               "base_robot", "runs the paper's topology only");
}

TEST(DesignStudyFile, OtherRefusals) {
  expect_error(replaced("key: wheel.friction", "key: wheel.colour"), "parameters[1].key", "is not a robot key");
  expect_error(replaced("unit: N/mm", "unit: mm"), "parameters[0].unit", "is not a unit of a stiffness");
  expect_error(replaced("lower: 2, upper: 5", "lower: 5, upper: 2"), "parameters[0].upper", "must be greater than lower");
  expect_error(replaced("module: 14in, diameters_in", "module: 15in, diameters_in"), "constraints[0].module",
               "is not an arm module of the base robot");
  expect_error(replaced("LN_SBPLX", "LN_BFGS"), "search.local_algorithm", "allowed: LN_SBPLX");
  expect_error(replaced("kind: bore_span", "kind: fits"), "constraints[0].kind", "allowed: bore_span");
  expect_error(replaced("obstacle: step", "obstacle: ledge"), "objective.obstacle", "allowed: step");
}

}  // namespace
