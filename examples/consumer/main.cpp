// An application of the contimo SDK: asks a running contimod for an inverse kinematics solution, a trajectory
// and its status, through contimo::client (find_package(contimo), CMakeLists.txt here).
//   contimo-consumer DOMAIN     exit 0 when every answer is ok, 4 when no daemon answers, 1 otherwise
#include <chrono>
#include <cstdlib>
#include <iostream>

#include "contimo_client/client.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: contimo-consumer DOMAIN\n";
    return 2;
  }
  contimo::client::ClientOptions options;
  options.domain = std::atoi(argv[1]);
  contimo::client::Client client(options);  // the loopback profile, as every contimo program
  if (!client.wait_for_service(std::chrono::seconds(10))) {
    std::cerr << "contimo-consumer: no daemon on domain " << options.domain << "\n";
    return 4;
  }

  contimo::IkRequest ik;
  ik.target = contimo::Vec3(0.075, 0.0, -0.175);
  const contimo::client::Result r = client.ik("cdr", ik);
  if (!r.ok()) {
    std::cerr << "contimo-consumer: ik: " << r.message << "\n";
    return 1;
  }
  const contimo::Vec3 q = r.solution.actuation;
  std::cout << "ik actuation " << q.x() << " " << q.y() << " " << q.z() << "\n";

  const char* spec =
      R"({"v_max": 0.05, "a_max": 0.2, "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.05, 0, -0.2]}}]})";
  const contimo::client::Result p = client.plan("cdr", spec);
  const contimo::Trajectory t = contimo::client::trajectory_of(p);
  if (t.status != contimo::Status::ok) {
    std::cerr << "contimo-consumer: plan: " << (t.message.empty() ? p.message : t.message) << "\n";
    return 1;
  }
  std::cout << "plan samples " << t.samples.size() << " duration " << t.duration << "\n";

  const auto statuses = client.status(std::chrono::seconds(3));
  if (statuses.empty()) return 4;
  std::cout << "status version " << statuses.front().version << " robots " << statuses.front().robots.size() << "\n";
  return 0;
}
