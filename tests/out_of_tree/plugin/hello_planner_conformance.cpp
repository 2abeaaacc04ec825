// The framework's planner conformance suite, run against hello_planner through its config.
#include <manip/testing/planner_suite.hpp>

using manip::testing::PlannerConformance;
INSTANTIATE_TEST_SUITE_P(HelloPlanner, PlannerConformance,
                         ::testing::Values(manip::testing::Setup{"hello", HELLO_PLANNER_CONFIG}),
                         manip::testing::SetupName());
