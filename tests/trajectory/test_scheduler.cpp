// The pick-and-place scheduler: job lists, concurrent planning, refused jobs and the re-planned next job.
#include <gtest/gtest.h>

#include <atomic>

#include "contimo_test/robots.hpp"
#include "scheduler.hpp"

namespace contimo {
namespace {

pnp::PlanFn local_planner(const RobotModel& m, std::atomic<int>* calls = nullptr) {
  return [&m, calls](const std::string&, const MotionSpec& spec) {
    if (calls) ++*calls;
    return std::async(std::launch::async, [&m, spec] { return plan_trajectory(m, spec); });
  };
}

TEST(PickAndPlace, SchedulesJobsInOrderWithTheirDurations) {
  const auto cdr = test::shipped("cdr");
  const pnp::JobList list = pnp::parse_jobs(R"({"robot": "cdr", "home": [0, 0, -0.2], "v_max": 0.4, "a_max": 4,
    "jobs": [{"name": "a", "pick": [-0.1, 0, -0.225], "place": [0.1, 0.05, -0.225]},
             {"name": "b", "pick": [0, 0.1, -0.22], "place": [0.05, -0.1, -0.22]}]})");
  const pnp::Schedule s = pnp::schedule(list, local_planner(*cdr), 2);
  ASSERT_EQ(s.jobs.size(), 2u);
  EXPECT_EQ(s.refused, 0);
  for (std::size_t i = 0; i < 2; ++i) {
    const Trajectory alone = plan_trajectory(*cdr, pnp::job_motion(list, i));
    EXPECT_EQ(s.jobs[i].status, Status::ok);
    EXPECT_DOUBLE_EQ(s.jobs[i].duration, alone.duration);
  }
  EXPECT_DOUBLE_EQ(s.jobs[1].start, s.jobs[0].duration);
  EXPECT_DOUBLE_EQ(s.cycle_time, s.jobs[0].duration + s.jobs[1].duration);
}

TEST(PickAndPlace, AJobAfterARefusedOneStartsFromTheLastAcceptedPlace) {
  const auto cdr = test::shipped("cdr");
  const pnp::JobList list = pnp::parse_jobs(R"({"jobs": [
      {"name": "ok", "pick": [-0.1, 0, -0.225], "place": [0.1, 0.05, -0.225]},
      {"name": "too low", "pick": [0, 0, -0.6], "place": [0, 0, -0.2]},
      {"name": "next", "pick": [0, 0.1, -0.22], "place": [0, 0, -0.19]}]})");
  std::atomic<int> calls{0};
  const pnp::Schedule s = pnp::schedule(list, local_planner(*cdr, &calls), 3);
  EXPECT_EQ(s.refused, 1);
  EXPECT_NE(s.jobs[1].status, Status::ok);
  EXPECT_FALSE(s.jobs[1].message.empty());
  EXPECT_EQ(s.jobs[2].status, Status::ok);
  EXPECT_EQ(calls.load(), 4);  // three planned at once, the third again from job 1's place
  pnp::JobList from_first = list;
  from_first.jobs.erase(from_first.jobs.begin() + 1);
  EXPECT_DOUBLE_EQ(s.jobs[2].duration, plan_trajectory(*cdr, pnp::job_motion(from_first, 1)).duration);
}

TEST(PickAndPlace, BadJobListsNameTheProblem) {
  EXPECT_THROW(pnp::parse_jobs("{}"), std::invalid_argument);
  try {
    pnp::parse_jobs(R"({"jobs": [{"pick": [0, 0], "place": [0, 0, 0]}]})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "jobs[0].pick: expected an array of 3 numbers [m]");
  }
}

}  // namespace
}  // namespace contimo
