#include "scheduler.hpp"

#include <chrono>
#include <cstdio>
#include <deque>
#include <nlohmann/json.hpp>
#include <sstream>

namespace contimo::pnp {
namespace {

using nlohmann::json;

Vec3 vec3(const json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument(key + ": expected an array of 3 numbers [m]");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!j[static_cast<std::size_t>(i)].is_number()) throw std::invalid_argument(key + ": expected numbers");
    v(i) = j[static_cast<std::size_t>(i)].get<double>();
  }
  return v;
}

double number_or(const json& j, const char* key, double fallback) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw std::invalid_argument(std::string(key) + ": expected a number");
  return j[key].get<double>();
}

MotionSpec motion_from(const JobList& list, const Vec3& from, const Job& job) {
  MotionSpec spec;
  spec.v_max = list.v_max;
  spec.a_max = list.a_max;
  spec.segments.push_back(line(from, job.pick));  // approach (zero length when already there)
  for (const Segment& s : pick_and_place(job.pick, job.place, list.lift, list.dwell, list.dwell)) spec.segments.push_back(s);
  return spec;
}

}  // namespace

JobList parse_jobs(const std::string& text) {
  json j;
  try {
    j = json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("expected an object with a 'jobs' array");
  JobList l;
  if (j.contains("robot")) l.robot = j["robot"].get<std::string>();
  if (j.contains("home")) l.home = vec3(j["home"], "home");
  l.lift = number_or(j, "lift", l.lift);
  l.dwell = number_or(j, "dwell", l.dwell);
  l.v_max = number_or(j, "v_max", l.v_max);
  l.a_max = number_or(j, "a_max", l.a_max);
  if (!j.contains("jobs") || !j["jobs"].is_array()) throw std::invalid_argument("jobs: missing or not an array");
  for (std::size_t i = 0; i < j["jobs"].size(); ++i) {
    const json& job = j["jobs"][i];
    const std::string where = "jobs[" + std::to_string(i) + "]";
    Job k;
    k.name = job.contains("name") ? job["name"].get<std::string>() : "job " + std::to_string(i + 1);
    if (!job.contains("pick") || !job.contains("place")) throw std::invalid_argument(where + ": needs pick and place");
    k.pick = vec3(job["pick"], where + ".pick");
    k.place = vec3(job["place"], where + ".place");
    l.jobs.push_back(k);
  }
  return l;
}

MotionSpec job_motion(const JobList& list, std::size_t i) {
  return motion_from(list, i == 0 ? list.home : list.jobs[i - 1].place, list.jobs[i]);
}

Schedule schedule(const JobList& list, const PlanFn& plan, std::size_t in_flight) {
  using clock = std::chrono::steady_clock;
  struct Pending {
    std::size_t index;
    std::future<Trajectory> answer;
    clock::time_point sent;
  };
  in_flight = std::max<std::size_t>(1, in_flight);
  Schedule out;
  out.jobs.resize(list.jobs.size());
  std::vector<Trajectory> planned(list.jobs.size());
  std::deque<Pending> pending;
  std::size_t next = 0;
  // Every job's motion starts at the previous job's place pose, so all can be planned at once.
  while (next < list.jobs.size() || !pending.empty()) {
    while (next < list.jobs.size() && pending.size() < in_flight) {
      pending.push_back({next, plan(list.robot, job_motion(list, next)), clock::now()});
      ++next;
    }
    Pending p = std::move(pending.front());
    pending.pop_front();
    planned[p.index] = p.answer.get();
    out.jobs[p.index].planning_ms = std::chrono::duration<double, std::milli>(clock::now() - p.sent).count();
  }
  // Assemble in order; after a refused job the robot is still at the last accepted place pose, so the next
  // job's approach differs from what was planned and is planned again from there.
  Vec3 at = list.home;
  double t = 0.0;
  for (std::size_t i = 0; i < list.jobs.size(); ++i) {
    ScheduledJob& sj = out.jobs[i];
    sj.name = list.jobs[i].name;
    const Vec3 planned_from = i == 0 ? list.home : list.jobs[i - 1].place;
    Trajectory tr = std::move(planned[i]);
    if ((planned_from - at).norm() > 0.0) {
      const auto t0 = clock::now();
      tr = plan(list.robot, motion_from(list, at, list.jobs[i])).get();
      sj.planning_ms += std::chrono::duration<double, std::milli>(clock::now() - t0).count();
    }
    sj.status = tr.status;
    sj.message = tr.message;
    sj.start = t;
    if (tr.status == Status::ok) {
      sj.duration = tr.duration;
      sj.samples = tr.samples.size();
      t += tr.duration;
      at = list.jobs[i].place;
    } else {
      ++out.refused;
    }
  }
  out.cycle_time = t;
  return out;
}

std::string schedule_text(const JobList& list, const Schedule& s) {
  std::ostringstream o;
  char buf[256];
  o << "pick-and-place schedule for " << list.robot << ": " << list.jobs.size() << " jobs, v_max " << list.v_max
    << " m/s, a_max " << list.a_max << " m/s^2, lift " << list.lift << " m, dwell " << list.dwell << " s\n";
  o << "  job              start [s]  duration [s]  samples  answered [ms]  status\n";
  for (const ScheduledJob& j : s.jobs) {
    std::snprintf(buf, sizeof buf, "  %-16s %9.3f  %12.3f  %7zu  %13.2f  %s\n", j.name.c_str(), j.start, j.duration,
                  j.samples, j.planning_ms, to_string(j.status));
    o << buf;
    if (j.status != Status::ok) o << "      refused: " << j.message << "\n";
  }
  std::snprintf(buf, sizeof buf, "  total cycle time %.3f s, %d refused\n", s.cycle_time, s.refused);
  o << buf;
  return o.str();
}

std::string schedule_json(const JobList& list, const Schedule& s) {
  json j;
  j["robot"] = list.robot;
  j["cycle_time"] = s.cycle_time;
  j["refused"] = s.refused;
  j["jobs"] = json::array();
  for (const ScheduledJob& k : s.jobs)
    j["jobs"].push_back({{"name", k.name}, {"status", to_string(k.status)}, {"message", k.message}, {"start", k.start},
                         {"duration", k.duration}, {"samples", k.samples}, {"planning_ms", k.planning_ms}});
  return j.dump();
}

}  // namespace contimo::pnp
